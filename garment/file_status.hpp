// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Why a path cannot be used as an existing file or folder, in words, for the
// messages of every reader and of the runner.
//
//   if (auto why = nt::missing_reason(path); !why.empty()) throw FileError(path.string() + ": " + why);

#include <filesystem>
#include <string>
#include <system_error>

namespace nt {

// Empty when `path` exists (following symbolic links); otherwise "does not
// exist", "is a symbolic link to a missing path", "is a loop of symbolic
// links", or the operating system's reason ("permission denied", ...).
inline std::string missing_reason(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status)) return "";
  if (ec == std::errc::too_many_symbolic_link_levels) return "is a loop of symbolic links";
  std::error_code lec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, lec)))
    return "is a symbolic link to a missing path";
  if (ec && ec != std::errc::no_such_file_or_directory) return "cannot be reached: " + ec.message();
  return "does not exist";
}

}  // namespace nt
