#pragma once
/// @file
/// A count of every global operator new in the trackline_tests binary, for tests that show
/// a code path allocates nothing: read `allocations()` before and after, expect no change.
/// allocation_counter.cpp replaces the global operator new/delete once for the whole binary
/// (every tests/unit/*.cpp is linked into it); the replacement forwards to malloc/free, so
/// it is harmless for the other tests.

namespace trackline::test {

/// Calls of any global operator new (plain, array, aligned, nothrow) since the program
/// started, from every thread.
[[nodiscard]] long allocations() noexcept;

}  // namespace trackline::test
