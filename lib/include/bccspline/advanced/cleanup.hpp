#pragma once
#include "bccspline/export.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// Every file the library writes (volumes, images, OutputFiles) goes to a temporary file next to
// its target first, renamed onto the target when complete. A program killed by a signal would
// leave those temporary files behind; a program that takes SIGINT and SIGTERM (a thread that
// sigwait()s for them, or a handler) can call this to remove every temporary file the library
// holds at that moment (and the folders OutputFiles made for them, where empty), then re-raise
// the signal. docs/api.md says why the bccspline program waits for them in a thread. Async-signal-safe: it calls unlink(),
// rmdir() and nanosleep() and reads lock-free atomics, nothing else. Files being renamed onto
// their targets are not affected (those renames run with the termination signals blocked), and
// finished outputs are never removed. It is for a program about to end: from the call on, a
// thread of the library that would create or rename a file waits (for that end) instead, so
// that no file appears after the removal.
void remove_temporary_files() noexcept;

}  // namespace bccspline
