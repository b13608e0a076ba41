// PartAware core: the one way every output file of the library and the tool is written:
// completely or not at all. VTK-free.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace partaware
{

/// Writes the file `path` all at once or not at all.
///
/// `write` receives the name of a new, empty temporary file in the folder of `path` (so the
/// final rename stays on one file system) and fills it by name, so any writer that takes a file
/// name can be used (VTK's writers, the OFF and .seg writers). The temporary file is then
/// flushed to disk and renamed over `path`: a reader sees the old file or the new one, never a
/// part. When `write` throws, or the flush or the rename fails, the temporary file is removed and
/// any previous file at `path` stays as it was; the exception of `write` propagates as it is,
/// the others are std::runtime_error "path: reason".
void WriteFileAtomically(
  const std::string& path, const std::function<void(const std::string& temporaryPath)>& write);

/// The same for bytes already in memory.
void WriteFileAtomically(const std::string& path, std::string_view contents);

} // namespace partaware
