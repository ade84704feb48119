// Writing an output folder so that a failed or interrupted run leaves the
// previous folder untouched: everything goes into a temporary sibling folder,
// which replaces the target only when commit() is called.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace climbcover::io {

// The files one kind of output folder holds. Replacing a folder deletes what
// was in it, so an existing target is replaced only when it holds nothing
// else: `plan assets -o .` must not wipe the user's working folder.
struct FolderKind {
  std::string what;                // "a plan folder", for messages
  std::vector<std::string> files;  // every name its writers put in it
};

// What commit() does with an existing target.
enum class Existing {
  replace,  // the new folder replaces it whole; refused if it holds a name not in kind.files
  update,   // everything in it but kind.files is carried over (track adding track.csv to a plan):
            // files hard-linked (the same bytes, already durable), folders copied
};

class AtomicDir {
 public:
  // Creates `<parent>/.<name>.tmp-<pid>-<n>` beside `target`, after removing
  // such leftovers of killed runs (their process no longer exists). Throws
  // InputError when the parent folder cannot be created or written, or
  // (Existing::replace) when `target` holds something `kind` does not.
  // Existing::update links or copies the rest of `target` into path() at once.
  AtomicDir(const std::filesystem::path& target, const FolderKind& kind, Existing existing = Existing::replace);

  // The constructor's checks that need no output, for commands to run
  // before their long work: throws the InputError the constructor would
  // for a target that is a file, a parent that cannot be made or written
  // (probed), or (replace) a folder holding something else.
  static void checkReplaceable(const std::filesystem::path& target, const FolderKind& kind);
  ~AtomicDir();  // removes the temporary folder unless committed
  AtomicDir(const AtomicDir&) = delete;
  AtomicDir& operator=(const AtomicDir&) = delete;

  // Where to write the files.
  const std::filesystem::path& path() const { return tmp_; }
  // Runs `write(path())`. An InputError it throws (a full disk, say) is
  // thrown again with the temporary folder's path replaced by the target's:
  // the user reads "assets/cloud.pcd: ...", the file they asked for, not a
  // hidden folder that is gone by the time they look.
  void fill(const std::function<void(const std::filesystem::path&)>& write);
  // Waits until every file in path() is on disk (fdatasync, also those not
  // written by writeFile, such as cloud.pcd), then replaces `target` by the
  // temporary folder: one atomic exchange
  // (renameat2 RENAME_EXCHANGE) when a target exists, so a kill at any
  // moment leaves the old folder or the new one, complete. Where the
  // filesystem cannot exchange, the old target is moved aside first and
  // removed only after the new one is in place.
  void commit();

 private:
  std::filesystem::path target_, tmp_;
  std::vector<std::string> linked_;  // carried over by hard link: not synced again
  bool committed_ = false;
};

// Writes `data` to `file` through a temporary file in the same folder,
// fsynced and renamed into place. Throws InputError naming `file` on failure.
void writeFileAtomic(const std::filesystem::path& file, const std::string& data);
// The same for a writer that insists on a file name of its own (rosbag):
// `write` fills the temporary sibling it is given, which is then renamed
// into place; on any throw the sibling is removed and `file` is untouched.
void writeFileAtomicWith(const std::filesystem::path& file,
                         const std::function<void(const std::filesystem::path& tmp)>& write);
// Writes `data` to `file` (no rename), checking every write, and starts its
// write-back; AtomicDir::commit waits for every file of the folder before the
// rename. For files inside an AtomicDir. Throws InputError naming `file` on
// failure (e.g. disk full).
void writeFile(const std::filesystem::path& file, const std::string& data);
// Reads a whole file; throws InputError naming it when unreadable.
std::string readFile(const std::filesystem::path& file);

}  // namespace climbcover::io
