// SPDX-License-Identifier: MIT
// An output folder for a coupling test in the system's temporary directory, one per process
// (CTest runs tests side by side), removed when the test is done with it (also when the run
// under test throws).
#pragma once

#include <unistd.h>  // getpid

#include <filesystem>
#include <string>
#include <system_error>

namespace chutewear::test {

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace chutewear::test
