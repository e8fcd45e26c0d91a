// The POSIX steps every writer of the engine shares (file_io.cpp, recorder.cpp): opening a device
// or FIFO in place, creating a temporary file exclusively, checked writes, and a rename that never
// replaces anything but a regular file. Private to the engine. Reentrant, any thread.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace kjosim::file_ops {

/// "a FIFO", "a character device", "a folder"... for messages.
std::string kindWords(mode_t mode);

/// Opens a character device or FIFO for writing without creating or truncating anything. A FIFO
/// is opened with O_NONBLOCK (no reader: an error at once, never a wait), then made blocking.
/// Returns the fd, or -1 with *why.
int openStream(const std::string& path, std::string* why);

/// Creates path with O_CREAT|O_EXCL|O_NOFOLLOW (mode 0644), so a planted link or file at the name
/// is never written through. A stale entry there (anything but a folder) is unlinked first: the
/// name is ours, and removing a link does not touch what it points to. Returns the fd, or -1
/// with *why ("No such file or directory", "it is a folder").
int createExclusive(const std::string& path, std::string* why);

/// write() until done; false with *why ("write failed: No space left on device").
bool writeAll(int fd, const char* data, std::size_t size, std::string* why);

/// close() and report its error (the last chance to hear of a failed write on some filesystems).
bool closeChecked(int fd, std::string* why);

/// rename(from, to) only if `to` is absent or a regular file: never over a link, a device, a FIFO
/// or a folder. False with *why.
bool renameOverRegular(const std::string& from, const std::string& to, std::string* why);

}  // namespace kjosim::file_ops
