// eyehand's own optional modules: shared objects that carry a heavy dependency most processes
// never use. OpenCV's image codecs and its video I/O, linked directly, bring about 230 more
// shared libraries (GDAL, GDCM, Poppler, FFmpeg, GStreamer); loading and binding them cost
// every start of the program 0.17 of its 0.20 s, paid again by each sweep worker. Behind a
// module, only a process that encodes an image or opens a camera pays it, once.
// A module lives in the folder `eyehand` beside the library that loads it (build/lib/eyehand,
// or LIBDIR/eyehand installed). It is built with the rest of eyehand, so C++ types cross the
// boundary; its entry returns a table whose first field is a version both sides compare.
#pragma once

#include <stdexcept>
#include <string>

namespace eyehand {

// The address of `entry` in the module `file` (e.g. "libeyehand_image_codecs.so"), loading it
// the first time. `anchor` is the address of any function of the calling library: the
// module is looked for in ANCHOR_DIR/eyehand, then ANCHOR_DIR/../lib/eyehand (a program linked
// statically sits in bin/), then the install folder. Thread-safe (the dynamic loader's lock).
// Throws std::runtime_error naming every folder looked in and the loader's message.
void* module_entry(const std::string& file, const char* entry, const void* anchor);

// The table a module's entry returns (a struct whose first field `version` must equal
// Table::kVersion): from `linked_entry` when the build links the module's code in (the fuzz
// targets, EYEHAND_LINKED_MODULES), else from the module file. Throws std::runtime_error
// naming the module when it cannot be loaded or is of another version.
template <class Table>
const Table& module_table(const std::string& file, const char* entry, const void* anchor, const Table* (*linked_entry)()) {
  using Entry = const Table* (*)();
  const Entry get = linked_entry ? linked_entry : reinterpret_cast<Entry>(module_entry(file, entry, anchor));
  const Table* table = get();
  if (!table || table->version != Table::kVersion)
    throw std::runtime_error("eyehand's module " + file + " is of another version than this eyehand: build or install eyehand whole");
  return *table;
}

}  // namespace eyehand
