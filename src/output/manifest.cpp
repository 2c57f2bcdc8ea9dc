#include "trackline/output/manifest.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <vector>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace trackline::io {
namespace {

namespace fs = std::filesystem;

/// An EVP digest context for SHA-256, freed on every path out.
class Sha256 {
 public:
  Sha256() : context_(EVP_MD_CTX_new(), &EVP_MD_CTX_free) {
    if (!context_ || EVP_DigestInit_ex(context_.get(), EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("OpenSSL cannot start a SHA-256 digest");
  }
  void add(const char* data, std::size_t size) {
    if (EVP_DigestUpdate(context_.get(), data, size) != 1) throw std::runtime_error("OpenSSL SHA-256 update failed");
  }
  [[nodiscard]] std::string hex() {
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int size = 0;
    if (EVP_DigestFinal_ex(context_.get(), digest.data(), &size) != 1)
      throw std::runtime_error("OpenSSL SHA-256 final failed");
    static constexpr char digits[] = "0123456789abcdef";
    std::string out;
    out.reserve(2 * size);
    for (unsigned int i = 0; i < size; ++i) {
      out += digits[digest[i] >> 4];
      out += digits[digest[i] & 0xF];
    }
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context_;
};

/// `file` relative to `dir` when it lies inside it, else as given.
std::string relative_name(const fs::path& file, const fs::path& dir) {
  const fs::path relative = file.lexically_normal().lexically_relative(dir.lexically_normal());
  if (relative.empty() || *relative.begin() == "..") return file.generic_string();
  return relative.generic_string();
}

/// The largest old manifest read for its file list [bytes]: far above any trackline writes
/// (a reproduce's is about 10 kB), so that a stray huge or endless file is not read.
constexpr std::uintmax_t kMaxOldManifest = std::uintmax_t{16} << 20;

/// Whether `relative` (a path from an old manifest) names a regular file below `dir`, reached
/// without "..", "." or a symlink on the way, of `bytes` bytes: one trackline wrote there.
bool is_own_old_file(const fs::path& dir, const fs::path& relative, std::uintmax_t bytes) {
  if (relative.empty() || relative.is_absolute() || relative.has_root_name()) return false;
  fs::path at = dir;
  std::error_code error;
  std::size_t left = static_cast<std::size_t>(std::distance(relative.begin(), relative.end()));
  for (const fs::path& part : relative) {
    if (part == ".." || part == "." || part.empty()) return false;
    at /= part;
    const fs::file_status status = fs::symlink_status(at, error);
    if (error) return false;
    if (--left > 0 ? !fs::is_directory(status) : !fs::is_regular_file(status)) return false;
  }
  return fs::file_size(at, error) == bytes && !error;
}

/// Marks for removal the files of dir/manifest.json (the previous run's) that `written`, the
/// relative names of the new batch, does not hold. A manifest that cannot be read or parsed
/// removes nothing.
void remove_previous_run_files(OutputBatch& batch, const fs::path& dir, const std::vector<std::string>& written) {
  const fs::path old = dir / "manifest.json";
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(old, error)) || error) return;
  const std::uintmax_t size = fs::file_size(old, error);
  if (error || size > kMaxOldManifest) return;
  std::ifstream in(old, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(size))) return;
  const Json manifest = Json::parse(text, nullptr, false);
  if (manifest.is_discarded() || !manifest.is_object()) return;
  const auto files = manifest.find("files");
  if (files == manifest.end() || !files->is_array()) return;
  for (const Json& file : *files) {
    if (!file.is_object()) continue;
    const auto path = file.find("path");
    const auto bytes = file.find("bytes");
    if (path == file.end() || !path->is_string() || bytes == file.end() || !bytes->is_number_unsigned()) continue;
    const std::string name = path->get<std::string>();
    if (name == "manifest.json" || std::find(written.begin(), written.end(), name) != written.end()) continue;
    if (is_own_old_file(dir, fs::path(name), bytes->get<std::uintmax_t>())) batch.remove_at_commit(dir / name);
  }
}

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  Sha256 digest;
  digest.add(bytes.data(), bytes.size());
  return digest.hex();
}

std::string sha256_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw OutputError(OutputError::Kind::write, "cannot read " + file.string() + " to hash it");
  Sha256 digest;
  std::array<char, 1 << 16> buffer{};
  while (in) {
    in.read(buffer.data(), buffer.size());
    digest.add(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw OutputError(OutputError::Kind::write, "cannot read " + file.string() + " to hash it");
  return digest.hex();
}

std::string utc_timestamp(std::chrono::system_clock::time_point time) {
  const auto since_epoch = time.time_since_epoch();
  const auto seconds = std::chrono::floor<std::chrono::seconds>(since_epoch);
  const auto milliseconds = std::chrono::duration_cast<std::chrono::milliseconds>(since_epoch - seconds).count();
  const std::time_t t = static_cast<std::time_t>(seconds.count());
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[96];  // room for any int the format could print, so the compiler sees no truncation
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1,
                utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, static_cast<int>(milliseconds));
  return text;
}

void add_manifest(OutputBatch& batch, const fs::path& dir, Json manifest) {
  Json files = Json::array();
  std::vector<std::string> written;
  for (const OutputBatch::File& file : batch.finish_streams()) {
    std::error_code error;
    const std::uintmax_t bytes = fs::file_size(file.temporary, error);
    if (error) {
      throw OutputError(OutputError::Kind::write, "cannot write " + file.final_path.string() + ": its temporary " +
                                                      file.temporary.string() + " was not written");
    }
    written.push_back(relative_name(file.final_path, dir));
    files.push_back(Json{{"path", written.back()},
                         {"bytes", bytes},
                         {"sha256", sha256_file(file.temporary)}});
  }
  remove_previous_run_files(batch, dir, written);
  manifest["finished"] = utc_timestamp(std::chrono::system_clock::now());
  manifest["files"] = std::move(files);
  batch.write(dir / "manifest.json", json_text(manifest));
}

}  // namespace trackline::io
