// The temporaries of atomic writes (atomic_file.h) and what happens to them when a run is
// killed. SIGTERM, SIGINT and SIGHUP remove every temporary the process still holds
// before the signal ends it. SIGKILL cannot be caught, so the next run that writes into
// the same folder removes the temporaries of processes that no longer run (their names
// carry the writer's PID). O_TMPFILE with linkat would avoid names altogether, but it
// is not available on every filesystem (tmpfs before Linux 3.11, NFS, overlays), and
// one mechanism everywhere is easier to trust.
#pragma once

#include <filesystem>

namespace wedge {

/// A new temporary name beside `target`: TARGET.tmp-PID-N.
std::filesystem::path temporary_for(const std::filesystem::path& target);

/// Registers `temporary` for removal on a terminating signal. Safe from several threads.
void track_temporary(const std::filesystem::path& temporary);

/// Takes `temporary` off the list (after it was renamed into place or removed).
void untrack_temporary(const std::filesystem::path& temporary);

/// Installs the SIGTERM, SIGINT and SIGHUP handlers that remove the tracked temporaries
/// and then end the process by the same signal. Idempotent.
void remove_temporaries_on_signals();

/// Removes, once per folder and process, the temporaries in `folder` whose writer's PID
/// no longer runs (what a SIGKILL left behind).
void remove_stale_temporaries(const std::filesystem::path& folder);

}  // namespace wedge
