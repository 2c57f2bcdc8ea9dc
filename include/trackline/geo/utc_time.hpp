#pragma once
/// @file
/// UTC instants as the GPX files write them (`2000-01-01T00:00:00Z`): `output.epoch`, the
/// time of t = 0 (docs/scenario-format.md, "Geographic routes").

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace trackline::geo {

/// Seconds since 1970-01-01T00:00:00Z of `text`, an ISO 8601 UTC instant
/// `YYYY-MM-DDTHH:MM:SSZ` (year 1 to 9999, a valid date, hours 0-23, minutes and seconds
/// 0-59); nullopt for anything else (no other zone, no fraction, no leap second).
[[nodiscard]] std::optional<std::int64_t> parse_utc(std::string_view text) noexcept;

/// `YYYY-MM-DDTHH:MM:SS.mmmZ` of `seconds` since 1970-01-01T00:00:00Z, rounded to the
/// millisecond.
[[nodiscard]] std::string format_utc(std::int64_t epoch_seconds, double offset_seconds);

}  // namespace trackline::geo
