// The FDO's fuzzy basis (control/fuzzy.hpp, paper eq. 13-14 and 63).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "support/test_support.hpp"
#include "trackline/control/fuzzy.hpp"
#include "trackline/core/error.hpp"

namespace test_fuzzy {

using trackline::FuzzyBasis;
using trackline::FuzzyParams;

// Paper eq. 63: mu_i(x) = exp(-(x + 0.1 (4 - i))^2), i = 1..7 (i = 1 is centred at -0.3).
double paper_membership(double x, int i) { return std::exp(-std::pow(x + 0.1 * (4 - i), 2)); }

TEST(FuzzyBasis, MembershipsAreThePapersGaussians) {
  const FuzzyBasis basis{FuzzyParams{}};
  EXPECT_NEAR(basis.centre(0), -0.3, 1e-15);
  EXPECT_EQ(basis.centre(3), 0.0);
  EXPECT_NEAR(basis.centre(6), 0.3, 1e-15);
  for (double x : {-2.0, -0.3, -0.05, 0.0, 0.1, 0.3, 1.7}) {
    const auto mu = basis.memberships(x);
    for (int i = 1; i <= 7; ++i) EXPECT_NEAR(mu[static_cast<std::size_t>(i - 1)], paper_membership(x, i), 1e-15) << "x = " << x << ", i = " << i;
  }
  EXPECT_EQ(basis.memberships(-0.3)[0], 1.0);  // a set's grade at its own centre
}

// At seeded random points: 49 non-negative entries summing to 1, each the product rule
// mu_i(x1) mu_j(x2) normalised by the sum over all 49 rules (eq. 13-14), rule 7 i + j.
TEST(FuzzyBasis, NormalisedProductBasisAtRandomPoints) {
  SCOPED_TRACE(trackline::test::seed_note());
  const FuzzyBasis basis{FuzzyParams{}};
  auto rng = trackline::test::engine(3);
  std::uniform_real_distribution<double> wide(-3.0, 3.0);
  std::uniform_real_distribution<double> narrow(-0.5, 0.5);  // where the sets overlap most
  for (int n = 0; n < 100 * trackline::test::cases(); ++n) {
    const double x1 = (n % 2 == 0) ? wide(rng) : narrow(rng);
    const double x2 = (n % 3 == 0) ? wide(rng) : narrow(rng);
    const FuzzyBasis::Vector v = basis(x1, x2);
    ASSERT_EQ(v.size(), 49u);
    double sum = 0.0;
    double normaliser = 0.0;
    for (int i = 1; i <= 7; ++i)
      for (int j = 1; j <= 7; ++j) normaliser += paper_membership(x1, i) * paper_membership(x2, j);
    for (std::size_t i = 0; i < 7; ++i) {
      for (std::size_t j = 0; j < 7; ++j) {
        const double entry = v[7 * i + j];
        EXPECT_GE(entry, 0.0);
        const double expected = paper_membership(x1, static_cast<int>(i) + 1) * paper_membership(x2, static_cast<int>(j) + 1) / normaliser;
        EXPECT_TRUE(trackline::test::near_relative(entry, expected, 1e-12, 1e-300)) << "x = (" << x1 << ", " << x2 << ") rule " << 7 * i + j;
        sum += entry;
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-14) << "x = (" << x1 << ", " << x2 << ")";
  }
}

// The basis stays finite and normalised over the range a run can reach (|w_e| well beyond
// pi, |r| beyond 1 rad/s).
TEST(FuzzyBasis, FiniteOverTheOperatingRange) {
  const FuzzyBasis basis{FuzzyParams{}};
  for (double x1 : {-20.0, -6.3, 0.0, 6.3, 20.0}) {
    for (double x2 : {-5.0, 0.0, 5.0}) {
      double sum = 0.0;
      for (double e : basis(x1, x2)) {
        ASSERT_TRUE(std::isfinite(e)) << x1 << ", " << x2;
        sum += e;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << x1 << ", " << x2;
    }
  }
}

TEST(FuzzyBasis, WidthAndSpacingScaleTheSets) {
  const FuzzyBasis basis{FuzzyParams{2.0, 0.5}};
  EXPECT_DOUBLE_EQ(basis.centre(0), -1.5);
  EXPECT_DOUBLE_EQ(basis.memberships(0.0)[4], std::exp(-std::pow(0.5 / 2.0, 2)));
}

TEST(FuzzyParamsValidation, RejectsBadWidthAndSpacing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Row {
    FuzzyParams p;
    const char* key;
  };
  for (const Row& row : {Row{{0.0, 0.1}, "controller.fdo.membership_width"}, Row{{nan, 0.1}, "controller.fdo.membership_width"},
                         Row{{1.0, -0.1}, "controller.fdo.membership_spacing"}}) {
    try {
      row.p.validate("controller.fdo");
      ADD_FAILURE() << row.key;
    } catch (const trackline::ParameterError& e) {
      EXPECT_EQ(e.where(), row.key);
    }
    EXPECT_THROW(FuzzyBasis{row.p}, trackline::ParameterError);
  }
}

}  // namespace test_fuzzy
