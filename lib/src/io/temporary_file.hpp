#pragma once
// Temporary files next to their targets, and the registry behind remove_temporary_files().
//
// Every file the library writes goes first to a temporary file in the target's folder (so that
// the final rename stays on one file system and is atomic). The temporary files that exist at
// any moment are registered here, in storage a signal handler can read, so that an interrupted
// program (SIGINT, SIGTERM) can remove them before it dies (cleanup.hpp).
#include <signal.h>

#include <string>

namespace bccspline::io {

// The folder part of `path` ("." when it has none) and its last component.
std::string folder_of(const std::string& path);
std::string name_of(const std::string& path);

// A new, empty file next to `path`: hidden (a leading dot), marked with its maker ("." NAME
// ".tmp-PID-HOST-XXXXXX" SUFFIX: this process's id and a hash of the machine's name; NAME
// shortened where the whole would pass the folder's NAME_MAX, so that a legal long output name
// still gets a legal temporary name), created exclusively, with the permissions of a new file
// (0666 less the umask), and registered. `suffix` keeps an extension a writer chooses its format
// by. Before it, the temporary files of `path` that processes of this machine which no longer
// exist left behind (killed by SIGKILL, which no handler sees) are removed. Returns the open
// descriptor and sets `created` to the name; throws FileError naming `path` on failure.
// Termination signals are blocked while the file is created and registered, so no handler
// runs between the two and misses it.
int create_temporary(const std::string& path, const std::string& suffix, std::string& created);

// A name next to `path` for a second link to it (".NAME.old-PID-N"), within NAME_MAX; not
// created and not registered.
std::string backup_name(const std::string& path);

// Removes a registered name from the registry (the file was renamed onto its target or
// unlinked). Unknown names are ignored.
void unregister_temporary(const std::string& created);

// A folder made for outputs (OutputFiles::make_folders): remove_temporary_files() removes it
// too, after the files, if it is empty by then. Unknown names are ignored by unregister_folder.
void register_folder(const std::string& folder);
void unregister_folder(const std::string& folder);

// Blocks SIGINT, SIGTERM, SIGHUP and SIGQUIT in this thread for its lifetime, and makes
// remove_temporary_files() wait until every block has ended: a few renames that must complete
// (or be undone) together are not cut in half by a signal, neither in this thread (the signal is
// delivered when the block ends) nor in another one (PoCL's workers, a tiled render's threads),
// whose handler waits. Once remove_temporary_files() has begun, a new (not nested) block waits
// for the program's end instead of starting: nothing is created after the handler's pass.
// Hold one only for a few system calls.
class SignalBlock {
 public:
  SignalBlock();
  ~SignalBlock();
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t saved_;
};

}  // namespace bccspline::io
