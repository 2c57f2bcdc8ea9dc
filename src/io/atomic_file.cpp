#include "trackline/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace trackline::io {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void throw_write_error(const fs::path& file, const std::string& what, const fs::path& temporary,
                                    int error) {
  throw OutputError(OutputError::Kind::write, "cannot write " + file.string() + ": " + what + " " +
                                                  temporary.filename().string() + ": " + std::strerror(error));
}

void remove_quietly(const fs::path& path) noexcept {
  std::error_code ignored;
  fs::remove(path, ignored);
}

/// Removes a temporary on every path out of `write_whole` but success.
struct RemoveUnlessKept {
  const fs::path& path;
  bool keep = false;
  ~RemoveUnlessKept() {
    if (!keep) remove_quietly(path);
  }
};

/// Closes a descriptor on every path out of `write_whole`.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

/// Writes `content` to `path`, the temporary of `final_path` (named in messages).
void write_whole(const fs::path& final_path, const fs::path& path, std::string_view content) {
  RemoveUnlessKept guard{path};
  Descriptor file{::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666)};
  if (file.fd < 0) throw_write_error(final_path, "creating temporary", path, errno);
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(file.fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_write_error(final_path, "writing temporary", path, errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // Without fsync a crash after the rename can leave an empty file under the final name on
  // file systems that delay allocation; the rename must publish data that is on disk.
  if (::fsync(file.fd) != 0 && errno != EINVAL) throw_write_error(final_path, "flushing temporary", path, errno);
  const int fd = file.fd;
  file.fd = -1;
  if (::close(fd) != 0) throw_write_error(final_path, "closing temporary", path, errno);
  guard.keep = true;
}

}  // namespace

void ensure_directory(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    throw OutputError(OutputError::Kind::create,
                      "cannot create output directory " + dir.string() + ": " + error.message());
  }
  // create_directories succeeds silently on an existing non-directory in some versions.
  if (!fs::is_directory(dir, error)) {
    throw OutputError(OutputError::Kind::create,
                      "cannot create output directory " + dir.string() + ": it exists and is not a directory");
  }
}

fs::path temporary_path(const fs::path& file) {
  return file.parent_path() / ("." + file.filename().string() + ".tmp." + std::to_string(::getpid()));
}

OutputBatch::~OutputBatch() { discard(); }

void OutputBatch::write(const fs::path& file, std::string_view content) {
  Entry entry{file, temporary_path(file)};
  write_whole(entry.final_path, entry.temporary, content);
  pending_.push_back(std::move(entry));
}

fs::path OutputBatch::reserve(const fs::path& file) {
  pending_.push_back(Entry{file, temporary_path(file)});
  return pending_.back().temporary;
}

std::vector<fs::path> OutputBatch::commit() {
  for (const Entry& e : pending_) {
    std::error_code error;
    if (!fs::is_regular_file(e.temporary, error)) {
      throw OutputError(OutputError::Kind::write, "cannot write " + e.final_path.string() + ": its temporary " +
                                                      e.temporary.string() + " was not written");
    }
    const fs::file_status target = fs::symlink_status(e.final_path, error);
    if (fs::exists(target) && !fs::is_regular_file(target)) {
      throw OutputError(OutputError::Kind::write,
                        "cannot write " + e.final_path.string() + ": it exists and is not a regular file");
    }
  }
  std::vector<fs::path> committed;
  committed.reserve(pending_.size());
  for (const Entry& e : pending_) {
    std::error_code error;
    fs::rename(e.temporary, e.final_path, error);
    if (error) {
      const std::string message =
          "cannot rename " + e.temporary.string() + " to " + e.final_path.string() + ": " + error.message();
      // Forget the entries already renamed: they are whole files now and must stay.
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(committed.size()));
      throw OutputError(OutputError::Kind::write, message);
    }
    committed.push_back(e.final_path);
  }
  pending_.clear();
  return committed;
}

void OutputBatch::discard() noexcept {
  for (const Entry& e : pending_) remove_quietly(e.temporary);
  pending_.clear();
}

}  // namespace trackline::io
