// The places the commands write to, checked before anything is opened: a folder where a
// file is needed, a file where a folder is needed, or a folder that is missing is exit 2
// with nothing written, not a failure halfway through a run.
#pragma once

#include <string>

namespace heavesim {

/// Why `dir` cannot be an output directory (made if missing, as create_directories
/// would): a file or other non-directory at it or at one of its parents, or a nearest
/// existing parent that is not writable. Empty when it can.
std::string OutputDirectoryFault(const std::string& dir);

/// Why `file` cannot be written (as path.partial, then renamed into place): a directory
/// at it, or a folder for it that neither exists nor is `made_dir` (the output directory
/// the command makes first). Empty when it can.
std::string OutputFileFault(const std::string& file, const std::string& made_dir = "");

}  // namespace heavesim
