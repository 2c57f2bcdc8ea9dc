#include "trackline/output/manifest.hpp"

#include <fcntl.h>
#include <openssl/evp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <vector>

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

/// Reads all of `fd` (a regular file) into `digest` or `text`; false on a read error.
bool read_all(int fd, Sha256* digest, std::string* text) {
  std::array<char, 1 << 16> buffer{};
  while (true) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n == 0) return true;
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (digest != nullptr) digest->add(buffer.data(), static_cast<std::size_t>(n));
    if (text != nullptr) text->append(buffer.data(), static_cast<std::size_t>(n));
  }
}

/// Closes a descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

/// Whether `manifest` is one trackline wrote: its "format" is manifest_format and its
/// "trackline" records a version, as app/provenance.cpp writes them.
bool is_trackline_manifest(const Json& manifest) {
  const auto format = manifest.find("format");
  const auto writer = manifest.find("trackline");
  if (format == manifest.end() || !format->is_string() || format->get<std::string>() != manifest_format) return false;
  if (writer == manifest.end() || !writer->is_object()) return false;
  const auto version = writer->find("version");
  return version != writer->end() && version->is_string() && !version->get<std::string>().empty();
}

/// How many notes one old manifest adds at most: a hand-made list of a million names must
/// not flood stderr.
constexpr std::size_t kMaxKeptNotes = 20;

/// Marks for removal the files of dir/manifest.json (the previous run's) that `written`, the
/// relative names of the new batch, does not hold, and that are provably trackline's: the
/// manifest is trackline's (is_trackline_manifest) and lists the file with its size and
/// SHA-256, the file lies below `dir` (no absolute name, "." or "..", no symlink on the way:
/// open_parent_below) and is a regular file whose content still has that hash. A listed file
/// that exists but fails a check is kept, with a note saying why (output_notes). A manifest
/// that cannot be read or parsed removes nothing.
void remove_previous_run_files(OutputBatch& batch, const fs::path& dir, const std::vector<std::string>& written) {
  const fs::path old = dir / "manifest.json";
  // O_NOFOLLOW | O_NONBLOCK and fstat: a symlink, FIFO or device named manifest.json is not
  // read (a FIFO would block forever).
  const Fd manifest_fd{::open(old.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC)};
  struct stat manifest_info {};
  if (manifest_fd.fd < 0 || ::fstat(manifest_fd.fd, &manifest_info) != 0 || !S_ISREG(manifest_info.st_mode)) return;
  if (static_cast<std::uintmax_t>(manifest_info.st_size) > kMaxOldManifest) return;
  std::string text;
  if (!read_all(manifest_fd.fd, nullptr, &text)) return;
  const Json manifest = Json::parse(text, nullptr, false);
  if (manifest.is_discarded() || !manifest.is_object()) return;
  const auto files = manifest.find("files");
  if (files == manifest.end() || !files->is_array()) return;
  const bool trackline = is_trackline_manifest(manifest);
  std::size_t kept = 0;
  const auto keep = [&](const std::string& name, const std::string& why) {
    if (++kept <= kMaxKeptNotes)
      add_output_note("kept " + (dir / name).string() + " although " + old.string() + " lists it: " + why);
    else if (kept == kMaxKeptNotes + 1)
      add_output_note("kept more files " + old.string() + " lists, for the same reasons");
  };
  for (const Json& file : *files) {
    if (!file.is_object()) continue;
    const auto path = file.find("path");
    const auto bytes = file.find("bytes");
    const auto sha256 = file.find("sha256");
    if (path == file.end() || !path->is_string()) continue;
    const std::string name = path->get<std::string>();
    if (name == "manifest.json" || std::find(written.begin(), written.end(), name) != written.end()) continue;
    const fs::path relative(name);
    const Fd parent{open_parent_below(dir, relative)};
    if (parent.fd < 0) {
      // Outside DIR or through a symlink: never touched, and only worth a note if it names
      // something inside DIR.
      if (!relative.empty() && !relative.has_root_path()) {
        std::error_code error;
        if (fs::exists(fs::symlink_status(dir / relative, error)))
          keep(name, "it is not plainly inside " + dir.string());
      }
      continue;
    }
    const std::string leaf = relative.filename().string();
    const Fd fd{::openat(parent.fd, leaf.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC)};
    if (fd.fd < 0) {
      struct stat link {};
      if (::fstatat(parent.fd, leaf.c_str(), &link, AT_SYMLINK_NOFOLLOW) == 0) keep(name, "it is not a regular file");
      continue;
    }
    struct stat info {};
    if (::fstat(fd.fd, &info) != 0 || !S_ISREG(info.st_mode)) {
      keep(name, "it is not a regular file");
      continue;
    }
    if (!trackline) {
      keep(name, "that manifest is not trackline's (no \"format\": \"" + std::string(manifest_format) +
                     "\" with a \"trackline\" version)");
      continue;
    }
    if (bytes == file.end() || !bytes->is_number_unsigned() || sha256 == file.end() || !sha256->is_string()) {
      keep(name, "the manifest records no size and SHA-256 for it");
      continue;
    }
    if (static_cast<std::uintmax_t>(info.st_size) != bytes->get<std::uintmax_t>()) {
      keep(name, "its size differs from the recorded one (changed since trackline wrote it)");
      continue;
    }
    Sha256 digest;
    if (!read_all(fd.fd, &digest, nullptr)) {
      keep(name, "it cannot be read to check its SHA-256");
      continue;
    }
    if (digest.hex() != sha256->get<std::string>()) {
      keep(name, "its SHA-256 differs from the recorded one (changed since trackline wrote it)");
      continue;
    }
    if (!input_named(dir / relative).empty()) {
      keep(name, "it is an input of this command");
      continue;
    }
    batch.remove_at_commit(
        StaleFile{dir, relative, static_cast<unsigned long long>(info.st_dev),
                  static_cast<unsigned long long>(info.st_ino), static_cast<long long>(info.st_size),
                  static_cast<long long>(info.st_mtim.tv_sec) * 1000000000LL + info.st_mtim.tv_nsec});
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
