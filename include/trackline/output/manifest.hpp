#pragma once
/// @file
/// Provenance: DIR/manifest.json, written into every output directory with the files it
/// describes (docs/cli.md, "Provenance"). It records what made the outputs (trackline's
/// version and git revision, the command line, the resolved inputs, the seeds, start and end
/// times) and every file written with its size and SHA-256, so that a result can be checked
/// and `--from DIR/manifest.json` can run it again.

#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>

#include "trackline/output/atomic_file.hpp"
#include "trackline/output/json.hpp"

namespace trackline::io {

/// The manifest format this version writes and reads: "trackline-manifest/1".
inline constexpr std::string_view manifest_format = "trackline-manifest/1";

/// SHA-256 (FIPS 180-4, through OpenSSL's libcrypto) of `bytes`: 64 lowercase hex digits.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

/// SHA-256 of the content of `file`, read in 64 KiB pieces.
/// @throws OutputError (write) if it cannot be read (the files hashed are the batch's own).
[[nodiscard]] std::string sha256_file(const std::filesystem::path& file);

/// `time` in UTC as ISO 8601 with milliseconds, e.g. "2026-12-17T08:35:39.123Z".
[[nodiscard]] std::string utc_timestamp(std::chrono::system_clock::time_point time);

/// Adds `dir`/manifest.json to `batch`, as its last file: `manifest` (what the command
/// records) with "finished" (now, utc_timestamp) and "files", one {path, bytes, sha256} per
/// file of the batch, in the order added, `path` relative to `dir` (a file outside `dir` keeps
/// its own path). Streams are finished first (OutputBatch::finish_streams) and every file is
/// read from its temporary, so the hashes are those of the files the commit makes visible.
/// It also marks the files of the previous run in `dir` for removal at the commit
/// (OutputBatch::remove_at_commit): those the old DIR/manifest.json lists that this batch
/// does not write (a rerun with --no-figures, or --format mat after csv), so that no file of
/// an earlier run is left beside the new data. Only files trackline wrote, unchanged since,
/// are removed: the old manifest is trackline's (its "format" is manifest_format and it
/// records a "trackline" version), it lists the file, the file lies below `dir` (no absolute
/// name, no "." or "..", no symlink on the way, opened with O_NOFOLLOW), is a regular file
/// whose size and SHA-256 equal the recorded ones, and is no input of the command. Any other
/// file it lists stays, with a note (output_notes) naming it and why; every file of the user
/// stays.
/// @throws OutputError (write) if a stream failed or a file cannot be read or written.
void add_manifest(OutputBatch& batch, const std::filesystem::path& dir, Json manifest);

}  // namespace trackline::io
