// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Writing a file so that readers see either the old content or the complete
// new content, never a half-written file: write a temporary file in the same
// folder, flush it to disk, then rename it over the destination.
//
//   nt::write_file_atomic(out_dir / "specification.json", text);

#include <filesystem>
#include <string>

namespace nt {

// Throws nt::FileError naming `path` and the operating system's reason; on
// failure the temporary file is removed and `path` is left as it was.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// A name in the folder of `path` for a library to write a temporary to,
// never the same twice in a process, nor that of another process.
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// For a file another library wrote (PCL's PLY writer, say) to `temporary` in
// the same folder, after the caller checked it is complete: flushes it to disk
// and renames it over `path`. Throws nt::FileError naming `path`; on failure the
// temporary is removed and `path` is left as it was.
void commit_file_atomic(const std::filesystem::path& temporary, const std::filesystem::path& path);

}  // namespace nt
