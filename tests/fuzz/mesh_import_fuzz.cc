// Fuzz target: a mesh file (what users bring: STL binary or ASCII, OBJ, PLY). The first byte picks
// the file's kind, the rest is its content; any input is imported or refused with a sentence
// (ImportMesh returns false), never more: no crash, no hang, no exception.
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "scene/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* kinds[] = {".stl", ".obj", ".ply", ".off"};
  const std::string path = qtree::fuzz::WriteInput(data + 1, size - 1, kinds[data[0] % 4]);
  qtree::scene::ImportedMesh mesh;
  std::string error;
  qtree::scene::ImportMesh(path, 1.0, qtree::scene::UpAxis::kZ, &mesh, &error);
  return 0;
}
