// An output folder written as one transaction (shadekit build, build --scene, --watch):
// interrupted by SIGINT/SIGTERM/SIGHUP/SIGQUIT at any point, failing on a full disk, a file
// size limit or a read-only folder, or racing another build into the same folder, it is left
// as it was or with every file of this write, never a mix. docs/engine-outputs.md, "Writing
// the output folder", says how; tests/robustness checks it on the real binary.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sk {

using OutputFiles = std::vector<std::pair<std::filesystem::path, std::string>>;

// Writes every file (a path under out_dir as given, and its bytes; a path given twice gets
// its last bytes). Files of the folder not in the list are left alone, as are their folders.
//  1. out_dir exists: it is flock()ed (another build writing it waits; still busy after
//     SHADEKIT_LOCK_TIMEOUT seconds, 60 by default: a "busy" error, nothing written).
//  2. The files are staged in a sibling folder "<parent>/.<name>.shadekit-staging-XXXXXX"
//     (or, for a destination on another file system than the parent, as a hidden temporary
//     file beside it), on up to `threads` threads. A failure or a fatal signal here removes
//     what was staged: the folder is as it was.
//  3. Commit, with those signals held until it is done: a new folder is the staging folder
//     renamed into place (one rename); into an existing folder each file is swapped in with
//     renameat2(RENAME_EXCHANGE), and a failure swaps the ones done back. The old files,
//     now in the staging folder, are removed with it; a held signal is then delivered.
// Returns false with *err: one message naming the file (or the folder) and the reason.
bool write_output_folder(const std::filesystem::path& out_dir, const OutputFiles& files, int threads,
                         std::string* err);

}  // namespace sk
