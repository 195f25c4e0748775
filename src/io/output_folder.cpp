// SPDX-License-Identifier: MIT
#include "io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/error.hpp"

namespace chutewear {

std::string read_folder_name(const YamlNode& node) {
  const std::string name = node.text();
  node.check(!name.empty() && name != "." && name != ".." &&
                 name.find_first_of("/\\") == std::string::npos,
             "must be a folder name (the default output folder is results/NAME): not empty, "
             "'.' or '..', and without '/' or '\\'");
  return name;
}

void check_output_folder(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw InputError(dir + ": exists and is not a folder; give --out a folder (new or existing)");
}

OutputFolderLock::OutputFolderLock(const std::string& dir) {
  check_output_folder(dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the output folder: " + ec.message());
  const std::string path = dir + "/.chutewear.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(path + ": cannot open the output folder's lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char owner[32] = {};
    const ssize_t n = ::pread(fd_, owner, sizeof owner - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError(dir + ": another chutewear run" +
                       (n > 0 ? " (process " + std::string(owner, static_cast<std::size_t>(n)) + ")"
                              : std::string()) +
                       " is writing to this folder; wait for it to end or give another --out");
    throw InputError(path + ": cannot lock the output folder: " + std::strerror(err));
  }
  // The owner's pid is only for the message a second run gets: a failed write is harmless.
  const std::string pid = std::to_string(::getpid());
  const bool noted = ::ftruncate(fd_, 0) == 0 &&
                     ::pwrite(fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
  static_cast<void>(noted);
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

void remove_temporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.path().extension() == ".tmp") std::filesystem::remove(entry.path(), ec);
}

}  // namespace chutewear
