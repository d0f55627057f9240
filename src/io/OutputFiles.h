// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Writing results so that no run ever replaces a file it did not write, and a failed or
// interrupted run (even by SIGKILL) leaves the previous complete set of results or the new
// complete set, never a mix and never a truncated file.
//
// - A single output file (the detections CSV, an artwork image, a video) is written under a
//   hidden temporary name beside it and renamed into place when complete (AtomicFile).
// - An output directory is filled as a hidden staging directory beside it and swapped with it
//   in one rename (renameat2 RENAME_EXCHANGE) when complete (OutputDirectory); the earlier
//   run's files go with the old directory, so no stale file of it remains.
// - Before any work, an existing output is checked to be a previous output of the same
//   command (its "tell": a CSV header, the vservo image tag, a Motion-JPEG AVI, ...) and
//   refused otherwise with one line naming it.
// - Every commit is refused (std::runtime_error naming the file, the previous output left as it
//   was) when a write failed (a full disk, a file-size limit: short writes are caught at the
//   flush and the close) or an interrupt is pending (io/InterruptRequest.h: Interrupted): the
//   one place where "complete" is decided for every command.

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vservo {

/// Recognises a file that a vservo command wrote.
using FileTell = std::function<bool(const std::filesystem::path &)>;

/// A CSV whose header line starts with `prefix` (its first columns: a later version that adds
/// columns is still recognised).
FileTell csv_header_starting(const std::string &prefix);
/// A text file whose first line starts with `prefix`.
FileTell text_starting(const std::string &prefix);
/// A PNG, PPM or JPEG carrying the vservo tag (io/TaggedImage.h).
FileTell vservo_image();
/// An AVI file (RIFF....AVI ), the container of the closed loop's Motion-JPEG videos.
FileTell avi_video();

/// One file (or a family of files) a command writes, and its tell.
struct OutputKind {
  std::string pattern;      ///< a file name, or an fnmatch(3) pattern ("*.png", "*/per_frame.csv")
  FileTell tell;
  std::string description;  ///< what the tell looks for, for messages ("a CSV starting 'step,t,'")
};

/// `name` as a CSV whose header starts with `header_prefix` (its first columns).
OutputKind csv_kind(const std::string &name, const std::string &header_prefix);
/// Images (`pattern`, e.g. "*.png") carrying the vservo tag: vservo's frames and plots.
OutputKind image_kind(const std::string &pattern);

/// Refuses to replace `file` unless it is missing or `kind` recognises it: throws
/// std::runtime_error "OPTION FILE exists and is not an output of COMMAND (expected ...)";
/// `command` is the program as a user runs it ("vservo detect").
/// `file` must not be a directory, nor "-" (standard output: a caller that can write there
/// handles it first). Removes temporaries left by a killed earlier run.
void check_replaceable(const std::filesystem::path &file, const OutputKind &kind, const std::string &command,
                       const std::string &option);

/// The hidden temporary name under which `path` is written: ".NAME.partial-PID.EXT" beside it
/// (the extension kept: it selects the format of OpenCV's writers).
std::filesystem::path temporary_path(const std::filesystem::path &path);

/// What becomes of a temporary when its run is killed (SIGKILL) before its commit.
enum class KilledRunTemporary {
  removed,  ///< a later run removes it: nothing in it was the user's
  kept,     ///< ".NAME.live-PID.EXT", never removed: rows of a live run that a user may want back
};

/// The temporary name of a KilledRunTemporary::kept file: ".NAME.live-PID.EXT" beside it.
std::filesystem::path kept_temporary_path(const std::filesystem::path &path);

/// Throws Interrupted (io/InterruptRequest.h) when an interrupt is pending: "`what` was
/// interrupted; `output` was left as it was". Every commit calls it first.
void check_not_interrupted(const std::filesystem::path &output);

/// True when `path` is an AVI whose RIFF size, written when the video is closed, matches the
/// file's size: a video an encoder finished (a short write leaves them apart).
bool is_complete_avi(const std::filesystem::path &path);

/// A file written under temporary_path() and renamed into place by commit() (its directory is
/// created when missing). Destroyed without commit(), it removes the temporary and leaves
/// `path` untouched.
class AtomicFile {
public:
  explicit AtomicFile(std::filesystem::path path, KilledRunTemporary killed = KilledRunTemporary::removed);
  virtual ~AtomicFile();
  AtomicFile(const AtomicFile &) = delete;
  AtomicFile &operator=(const AtomicFile &) = delete;

  std::ostream &stream() { return out_; }
  /// Flushes and closes the temporary; throws naming the file on a write error (disk full) or
  /// a non-finite number. Idempotent; commit() calls it.
  void finish_writing();
  /// finish_writing(), check_not_interrupted(), then renames the temporary to the final path.
  void commit();

  const std::filesystem::path &path() const { return path_; }

protected:
  std::ofstream out_;
  /// Set by AtomicTextFile: the first non-finite number written, which makes commit() fail.
  std::shared_ptr<std::string> non_finite_;

private:
  friend void commit_all(const std::vector<AtomicFile *> &files);
  void rename_into_place();

  std::filesystem::path path_;
  std::filesystem::path temporary_;
  bool finished_ = false;
  bool committed_ = false;
};

/// Commits several files as one set: every file is finished (a write error in any of them
/// throws before a single rename), then each is renamed into place.
void commit_all(const std::vector<AtomicFile *> &files);

/// An AtomicFile for text results. A non-finite number (NaN, inf) written into it makes
/// commit() throw std::runtime_error naming the file, and nothing is written: a computed
/// result that is not finite is an error, never a cell of a results file.
class AtomicTextFile : public AtomicFile {
public:
  explicit AtomicTextFile(std::filesystem::path path, KilledRunTemporary killed = KilledRunTemporary::removed);
};

/// The output directory of a command, filled in a staging directory and put in place whole.
class OutputDirectory {
public:
  /// Checks `dir` (before any work): missing, empty, or holding only files that `kinds`
  /// recognise (a previous output of `command`, e.g. "vservo track"); else throws
  /// std::runtime_error naming the first foreign entry and `option`. Refuses the current directory and its ancestors,
  /// and "-" (standard output cannot hold a directory).
  /// Creates the staging directory beside `dir` (so an unwritable place fails here).
  OutputDirectory(const std::filesystem::path &dir, std::string command, std::vector<OutputKind> kinds,
                  std::string option = "--out");
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory &) = delete;
  OutputDirectory &operator=(const OutputDirectory &) = delete;

  /// Where to write `name` (relative to the directory; must match one of the kinds) until
  /// commit(); parent directories inside the staging directory are created.
  std::filesystem::path file(const std::string &name) const;
  /// The staging directory (for a script that writes several declared files into it).
  const std::filesystem::path &staging() const { return staging_; }
  /// The directory as the user named it, for messages.
  const std::filesystem::path &path() const { return dir_; }
  /// True when `file` lies directly in this directory (e.g. a video named inside --out).
  bool holds(const std::filesystem::path &file) const;
  /// True when `file` lies in this directory or below it.
  bool contains(const std::filesystem::path &file) const;
  /// Where to write `file`, an output the user named by `option` (e.g. --video): directly in
  /// this directory, its staged path (it is then one of the set, and must match a kind); outside
  /// it, `file` itself after check_replaceable() with `kind`; deeper inside, refused (the swap
  /// of the directory would take it away).
  std::filesystem::path place(const std::filesystem::path &file, const OutputKind &kind, const std::string &option) const;

  /// Puts the staged files in place of the directory's contents in one rename and removes the
  /// previous run's files. Throws std::logic_error when a staged file matches no kind, and
  /// Interrupted when an interrupt is pending (the directory left as it was).
  void commit();

private:
  const OutputKind *kind_of(const std::string &relative) const;

  std::filesystem::path dir_;
  std::filesystem::path target_;   ///< absolute, symbolic links resolved
  std::filesystem::path staging_;
  std::string command_;
  std::vector<OutputKind> kinds_;
  bool committed_ = false;
};

}  // namespace vservo
