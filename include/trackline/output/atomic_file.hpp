#pragma once
/// @file
/// Whole-or-nothing output files. Every file of a batch is first written to a temporary
/// name in its own directory (".name.tmp.<pid>", so the final rename never crosses a file
/// system) and renamed over its final name only when the whole batch has been written; a
/// batch that is abandoned removes its temporaries. A reader never sees a half-written file.
/// Small files are handed over whole (`write`); a large one, such as a long run's
/// trajectory, is streamed to its temporary as it is produced (`open`), so its size never
/// has to fit in memory.

#include <signal.h>

#include <array>
#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace trackline::io {

/// An output that cannot be produced. The CLI maps `Kind::create` to exit code 73,
/// `Kind::write` to 74, `Kind::in_use` to 75 and `Kind::input` to 64 (usage).
class OutputError : public std::runtime_error {
 public:
  /// What failed: making the output directory (or it is not writable), writing/renaming a
  /// file inside it, the directory belongs to another running trackline, or a file to be
  /// written is one of the command's own inputs (register_input).
  enum class Kind { create, write, in_use, input };
  /// `message` is one line naming the file and the system's reason.
  OutputError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  /// Which of the two failed.
  [[nodiscard]] Kind kind() const noexcept { return kind_; }

 private:
  Kind kind_;
};

/// Creates `dir` and any missing parents.
/// @throws OutputError (create) if it cannot be created or exists and is not a directory.
void ensure_directory(const std::filesystem::path& dir);

/// Makes `dir` the output directory of this process until it exits: ensure_directory, a
/// check that files can be created in it (so that a long computation is not wasted on an
/// unwritable directory), and an exclusive flock(2) on the directory itself, held by a
/// descriptor that stays open to exit (no lock file is left in DIR). Claiming a directory
/// this process already holds is a no-op. Two trackline processes therefore never write
/// into one directory at once, so one run's files are never mixed with another's.
/// @throws OutputError (create) if `dir` cannot be created or written; (in_use) "DIR is in
/// use by another trackline (pid N)" if another process holds it.
void claim_output_directory(const std::filesystem::path& dir);

/// The signals that end a command and that an application cleans up after: SIGINT, SIGTERM,
/// SIGHUP. InterruptsBlocked blocks them.
inline constexpr std::array<int, 3> interrupt_signals{SIGINT, SIGTERM, SIGHUP};

/// What an interrupted process must undo so that it leaves nothing behind: kills the process
/// group of every running gnuplot (register_child_group), then unlinks every temporary of
/// every live OutputBatch. Async-signal-safe (the temporaries' names are kept as preallocated
/// C strings; no lock, no allocation), and errno is kept: for an application's handler of
/// interrupt_signals, which then lets the signal end the process. The library installs no
/// handler: the CLI's is app/interrupts.cpp; Python installs none (Ctrl-C stops a run
/// through sim/stop.hpp instead).
void clean_up_after_interrupt() noexcept;

/// Registers the process group `group` of a child (gnuplot) for the interrupt handler to kill;
/// false if the registry (64 slots) is full. Call with the signals blocked
/// (InterruptsBlocked) between spawning and registering, so that no signal falls in between.
bool register_child_group(int group) noexcept;
/// Forgets `group` once the child has been reaped.
void unregister_child_group(int group) noexcept;

/// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread while it lives (a commit's rename
/// loop, spawning a child); a signal that arrives meanwhile is delivered at the end.
class InterruptsBlocked {
 public:
  InterruptsBlocked() noexcept;
  ~InterruptsBlocked();
  InterruptsBlocked(const InterruptsBlocked&) = delete;
  InterruptsBlocked& operator=(const InterruptsBlocked&) = delete;

 private:
  sigset_t saved_;
};

/// Records `file`, which this process reads as input (a scenario, a sweep spec, a manifest
/// given to --from, a shard), by its device and inode (stat(2), following symlinks), so that
/// no OutputBatch ever writes over it, through any name (a symlink, a hard link, another
/// spelling of the path), and no stale-file removal deletes it. A file that cannot be stat'ed
/// is not recorded (it is not read either). Thread-safe.
void register_input(const std::filesystem::path& file) noexcept;

/// The input (as register_input was given it) that `file` is, following symlinks; empty if
/// `file` does not exist or is no input.
[[nodiscard]] std::string input_named(const std::filesystem::path& file);

/// Notes for the user from the outputs of this process so far, in order (a file of an
/// earlier run kept because it is no longer the one trackline wrote): the CLI prints each
/// on stderr after the command.
[[nodiscard]] std::vector<std::string> output_notes();
/// Adds one to output_notes(). Thread-safe.
void add_output_note(std::string note);

/// A file of an earlier run to remove at a commit (OutputBatch::remove_at_commit): its
/// name `relative` below `dir` and the identity of the file that was verified as
/// trackline's (output/manifest.hpp), which it must still have when it is removed.
struct StaleFile {
  std::filesystem::path dir;
  std::filesystem::path relative;
  unsigned long long device = 0;
  unsigned long long inode = 0;
  long long bytes = 0;
  long long modified_ns = 0;  ///< st_mtim in nanoseconds
};

/// A descriptor (O_DIRECTORY, close it) of the directory that holds `relative` below `dir`,
/// opened component by component with O_NOFOLLOW, so that no symlink on the way is followed
/// and nothing outside `dir` is reached; -1 if `relative` is empty, absolute, has a ".", ".."
/// or empty component, or a directory on the way is missing or a symlink. `dir` itself is
/// opened as named (the user chose it).
[[nodiscard]] int open_parent_below(const std::filesystem::path& dir, const std::filesystem::path& relative) noexcept;

/// The temporary name of `file`: ".<file name>.tmp.<pid>" in the same directory.
[[nodiscard]] std::filesystem::path temporary_path(const std::filesystem::path& file);

/// A set of output files that become visible together. Not copyable: it owns temporaries.
class OutputBatch {
 public:
  OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  /// Removes every temporary that was not committed.
  ~OutputBatch();

  /// Writes `content` to the temporary of `file` and flushes it to disk.
  /// @throws OutputError (write) if the temporary cannot be created or written (it is removed).
  void write(const std::filesystem::path& file, std::string_view content);

  /// Creates the temporary of `file` now and returns a buffered stream to it (64 KiB
  /// buffer, written with write(2)), for content produced piece by piece. Writing to the
  /// stream never throws and never allocates: a failed write(2) (disk full, file size
  /// limit) sets the stream's badbit, later writes are dropped, and `commit()` reports it.
  /// The stream stays valid until `commit()` or `discard()`; leave its exception mask at
  /// goodbit, the default.
  /// @throws OutputError (write) if the temporary cannot be created.
  [[nodiscard]] std::ostream& open(const std::filesystem::path& file);

  /// Registers `file` as one that another program (gnuplot, libmatio) writes, and returns
  /// the temporary name that program must write to. The temporary is created now, empty and
  /// exclusively (as every temporary: O_CREAT | O_EXCL | O_NOFOLLOW), so that the program
  /// truncates trackline's own file and never follows a link planted at that name; it must
  /// not be empty at the commit.
  /// @throws OutputError (write) if the temporary cannot be created.
  [[nodiscard]] std::filesystem::path reserve(const std::filesystem::path& file);

  /// Drops `file` (added by write, open or reserve) from the batch and removes its temporary:
  /// a figure gnuplot failed to render, so that the rest of the batch is committed without it.
  void forget(const std::filesystem::path& file) noexcept;

  /// Marks `file`, a file of an earlier run in the same directory that this batch does not
  /// write, to be removed at the commit, after the renames (output/manifest.hpp decides which).
  /// It is removed only if it is still the file verified then (same device, inode, size and
  /// modification time, reached without following a symlink) and no input of the command;
  /// otherwise it is kept and an output_notes() entry says why.
  void remove_at_commit(StaleFile file);

  /// A file of the batch: its final name and the temporary that holds its content until the
  /// commit.
  struct File {
    std::filesystem::path final_path;
    std::filesystem::path temporary;
  };

  /// Flushes every stream from `open()` to disk and closes it, as `commit()` does first, and
  /// returns every file added so far, in order, so that their content can be read (a
  /// manifest hashes it: output/manifest.hpp) before anything becomes visible. A
  /// `reserve()`d file is listed whether or not its writer has written it yet.
  /// @throws OutputError (write) if a stream failed, naming the file and the system's reason.
  std::vector<File> finish_streams();

  /// Renames every temporary over its final name. First it flushes every stream from
  /// `open()` to disk and closes it; a stream that failed fails the commit with the file's
  /// name and the system's reason. Before renaming anything it checks that
  /// every temporary exists and that no final name is taken by something other than a
  /// regular file, so the usual failures leave no file of the batch behind. The renames and
  /// the removals of `remove_at_commit` run with SIGINT, SIGTERM and SIGHUP blocked, so an
  /// interrupt comes before the first rename (nothing changes) or after the last.
  /// @return the final names, in the order they were added.
  /// @throws OutputError (write) on the first failure; the remaining temporaries are removed
  /// when the batch is discarded or destroyed.
  std::vector<std::filesystem::path> commit();

  /// Removes every temporary not yet committed.
  void discard() noexcept;

 private:
  /// The stream and descriptor behind an `open()`ed file (atomic_file.cpp).
  class StreamedFile;
  struct Entry {
    std::filesystem::path final_path;
    std::filesystem::path temporary;
    /// Set for an `open()`ed file until `commit()` closes it.
    std::unique_ptr<StreamedFile> stream;
    /// Its slot in the interrupt handler's registry of temporaries, -1 if none was free.
    int slot = -1;
    /// The temporary's device and inode once created, so that the commit renames only the
    /// file trackline created (not one put at its name since).
    unsigned long long device = 0;
    unsigned long long inode = 0;
    /// Written by another program (reserve): it must not be empty at the commit.
    bool reserved = false;
    /// Registers `temporary_name` with the interrupt handler.
    Entry(std::filesystem::path final_name, std::filesystem::path temporary_name,
          std::unique_ptr<StreamedFile> streamed = nullptr) noexcept;
    Entry(Entry&&) noexcept;
    Entry& operator=(Entry&&) noexcept;
    ~Entry();
  };
  std::vector<Entry> pending_;
  std::vector<StaleFile> stale_;
};

}  // namespace trackline::io
