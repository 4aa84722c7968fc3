#pragma once
// Files that are meant to be small (a scene, a campaign file, a token file,
// a spool entry, a trial record) read whole with a size bound. Only a regular
// file is read (symlinks followed): a directory reads as nothing, /dev/zero
// never ends and a FIFO blocks, so each is refused before it is opened. The
// read stops one byte past the bound, so a file that grows while it is read
// is refused too, and memory never exceeds the bound.
#include <cstddef>
#include <filesystem>
#include <string>

namespace semta {

struct SmallFile {
  std::string what;         // "scene file", "token file": how the error names the file
  std::size_t max_bytes;    // larger is refused
  bool input = true;        // true: a file the user gave (InputError, exit 2); false: one semta wrote (IoError)
};

// The file's bytes. Throws InputError (or IoError when !kind.input) naming the
// file and the reason: missing, not a regular file, larger than the bound,
// unreadable.
std::string read_small_file(const std::filesystem::path& file, const SmallFile& kind);

// Whether others than the owner may read the file (mode o+r or g+r): a secret
// kept in such a file is not a secret. False when the mode cannot be read.
bool readable_by_others(const std::filesystem::path& file);

}  // namespace semta
