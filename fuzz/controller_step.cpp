// libFuzzer target: a controller's sampled update() (control/sampled.hpp) fed an arbitrary
// sequence of (measurement, dt), with the invariant checks (sim/invariants.hpp) as oracle.
//
// Input layout (fuzz/README.md; fuzz/make_controller_seeds.py writes seeds in it):
//   byte 0     controller: 0 TLC, 1 NDO-TLC, 2 FDO-TLC (mod 3)
//   byte 1     bit 0 set: 7 parameter bytes follow, each mapped onto a valid range (below);
//              otherwise the defaults
//   then calls: one shape byte, whose bit pairs (from bit 0) give how y, psi, r and dt are
//   encoded — 0: 2 bytes scaled into the documented domain; 1: 8 raw bytes (any double,
//   NaN, inf, denormal); 2: 1 byte indexing a table of special values; 3: the previous value
//   of that field (no bytes). At most kMaxCalls calls.
//
// Oracle for each call, with the previous valid output P and the state S before it:
//   - non-finite measurement or dt not finite and > 0: status invalid_measurement;
//   - status invalid_measurement or numerical_fault: state bit-identical to S, output equal
//     to P bit for bit (rudder 0 before the first valid call);
//   - status ok: check_output, check_controller_state and check_estimate hold (every ok
//     output and kept state finite, FDO theta in its ball, |eta_hat| <= M_theta);
//   - inside the stable domain (every call so far with |y| <= 1e7 m, |psi| <= 1e3 rad,
//     |r| <= 1 rad/s and dt in [1e-6 s, min(1 s, half the RK4 step bound)]): status ok;
//   - the command through the steering machine RudderLimits{0.6109, 0.1745}.apply (35 deg,
//     10 deg/s) passes check_rudder.
// A violation, a crash or a sanitizer report is a finding.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

#include "trackline/control/controller.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/plant/rudder.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/scenario.hpp"

namespace {

using namespace trackline;

constexpr std::size_t kMaxCalls = 4096;

/// Bytes of the fuzz input, read front to back; past the end everything reads as 0.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}
  [[nodiscard]] bool empty() const noexcept { return position_ >= size_; }
  std::uint8_t byte() noexcept { return position_ < size_ ? data_[position_++] : 0; }
  std::uint16_t u16() noexcept { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
  double raw_double() noexcept {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(byte()) << (8 * i);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  /// A value in [lo, hi] from one byte, logarithmically spaced (lo > 0).
  double log_range(double lo, double hi) noexcept { return lo * std::pow(hi / lo, byte() / 255.0); }
  /// A value in [-bound, bound] from two bytes.
  double symmetric(double bound) noexcept { return bound * (u16() / 32767.5 - 1.0); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::array<double, 16> kSpecial{
    std::numeric_limits<double>::quiet_NaN(), kInf, -kInf, 0.0, -0.0,
    std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
    std::numeric_limits<double>::min(), std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
    1e200, -1e200, 1e-300, 1e7, 1e3, std::numeric_limits<double>::epsilon()};

/// The documented domain of each field [m, rad, rad/s, s] for encoding 0.
struct Domain {
  static constexpr double cross_track = 1e7;
  static constexpr double heading = 1e3;
  static constexpr double yaw_rate = 1.0;
  static constexpr double min_dt = 1e-6;
  static constexpr double max_dt = 1.0;
};

double decode(Reader& in, unsigned encoding, double previous, double domain_bound, bool is_dt) noexcept {
  switch (encoding) {
    case 0:
      if (is_dt) return Domain::min_dt * std::pow(Domain::max_dt / Domain::min_dt, in.u16() / 65535.0);
      return in.symmetric(domain_bound);
    case 1: return in.raw_double();
    case 2: return kSpecial[in.byte() % kSpecial.size()];
    default: return previous;
  }
}

[[noreturn]] void finding(const char* controller, std::size_t call, const char* rule, double value, double bound) {
  std::fprintf(stderr, "controller_step fuzz finding: %s call %zu: %s (value %.17g, bound %.17g)\n", controller, call,
               rule, value, bound);
  std::abort();
}

bool same_bits(const ControlOutput& a, const ControlOutput& b) noexcept {
  return std::memcmp(&a.rudder, &b.rudder, sizeof(double)) == 0 &&
         std::memcmp(&a.output_we, &b.output_we, sizeof(double)) == 0 &&
         std::memcmp(&a.nominal_we, &b.nominal_we, sizeof(double)) == 0 &&
         std::memcmp(&a.disturbance_estimate, &b.disturbance_estimate, sizeof(double)) == 0;
}

/// The same bits in every component of two controller states.
template <class State>
bool same_state_bits(const State& a, const State& b) noexcept {
  for (std::size_t i = 0; i < state_size_v<State>; ++i) {
    const double x = a[i], y = b[i];
    if (std::memcmp(&x, &y, sizeof(double)) != 0) return false;
  }
  return true;
}

template <class C>
void run(const C& law, double stable_dt, Reader& in, const char* name) {
  Sampled<C> controller(law);
  const RudderLimits steering{0.6109, 0.1745};
  ControlOutput last_valid{};
  double applied = 0.0;  // the rudder the steering machine holds [rad]
  bool in_domain = true;
  Measurement m{};
  double dt = 0.1;
  for (std::size_t call = 0; call < kMaxCalls && !in.empty(); ++call) {
    const unsigned shape = in.byte();
    m.cross_track = decode(in, shape & 3u, m.cross_track, Domain::cross_track, false);
    m.heading = decode(in, (shape >> 2) & 3u, m.heading, Domain::heading, false);
    m.yaw_rate = decode(in, (shape >> 4) & 3u, m.yaw_rate, Domain::yaw_rate, false);
    dt = decode(in, (shape >> 6) & 3u, dt, 0.0, true);

    const bool valid_input = all_finite(m) && dt > 0.0 && std::isfinite(dt);
    in_domain = in_domain && valid_input && std::abs(m.cross_track) <= Domain::cross_track &&
                std::abs(m.heading) <= Domain::heading && std::abs(m.yaw_rate) <= Domain::yaw_rate &&
                dt >= Domain::min_dt && dt <= stable_dt;

    const typename C::State before = controller.state();
    const ControlOutput out = controller.update(m, dt);

    if (!valid_input && out.status != UpdateStatus::invalid_measurement)
      finding(name, call, "invalid input reports invalid_measurement", static_cast<double>(out.status), 0.0);
    if (out.status == UpdateStatus::invalid_measurement || out.status == UpdateStatus::numerical_fault) {
      if (!same_state_bits(before, controller.state()))
        finding(name, call, "state unchanged bit for bit on a refused call", 0.0, 0.0);
      if (!same_bits(out, last_valid)) finding(name, call, "refused call holds the last valid output", out.rudder,
                                               last_valid.rudder);
      if (in_domain && out.status == UpdateStatus::numerical_fault)
        finding(name, call, "no numerical_fault inside the stable domain", dt, stable_dt);
    } else if (out.status == UpdateStatus::ok) {
      if (const auto v = check_output(out)) finding(name, call, v->rule.data(), v->value, v->bound);
      if (const auto v = check_controller_state(law, controller.state()))
        finding(name, call, v->rule.data(), v->value, v->bound);
      if (const auto v = check_estimate(law, out)) finding(name, call, v->rule.data(), v->value, v->bound);
      last_valid = out;
    } else {
      finding(name, call, "status is a known UpdateStatus", static_cast<double>(out.status), 0.0);
    }

    // The steering machine acts on the command over the elapsed time when that is usable.
    if (valid_input) {
      const double previous = applied;
      applied = steering.apply(out.rudder, previous, dt);
      if (const auto v = check_rudder(steering, applied, previous, dt)) finding(name, call, v->rule.data(), v->value, v->bound);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const unsigned type = in.byte() % static_cast<unsigned>(Controllers::size);  // registry order
  const unsigned flags = in.byte();
  ControllerParams params;
  params.type = ControllerType{type};
  if (flags & 1u) {
    // Valid ranges (model.md section 5.2), log-spaced around the paper's values.
    params.tlc.k = in.log_range(1e-4, 0.1);
    params.tlc.zeta = in.log_range(0.3, 2.0);
    params.tlc.omega_n = in.log_range(0.3, 10.0);
    params.ndo.gain = in.log_range(0.1, 10.0);
    params.fdo.epsilon = in.log_range(0.1, 10.0);
    params.fdo.beta = in.log_range(1.0, 5000.0);
    params.fdo.theta_bound = in.log_range(0.1, 100.0);
  }
  // Half the RK4 bound of the closed loop at rest, with the design model as vessel (the
  // NDO's gain c (1 + r^2) is at most 2c for |r| <= 1, hence the half).
  VesselParams design_vessel;  // a Nomoto vessel
  design_vessel.of<Nomoto>() = params.tlc.model;
  const double stable_dt = std::min(Domain::max_dt, 0.5 * SimulationParams::max_step(design_vessel, params));
  visit_controller_type(params.type, [&]<class C>(std::type_identity<C>) {
    run(make_controller_of<C>(params), stable_dt, in, C::name.data());
  });
  return 0;
}
