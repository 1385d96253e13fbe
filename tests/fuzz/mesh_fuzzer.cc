// libFuzzer target of the mesh files a scenario names (hull.mesh, payload.mesh), through
// the loader's own check (src/hydro/hull_mesh.h ReadClosedMesh, called by
// src/scenario/scenario_keys_hull.cc and scenario_keys_payload.cc), assimp reading the
// bytes from a temporary file. Built and run beside the scenario fuzzer
// (tests/fuzz/CMakeLists.txt builds heavesim-import.so beside it; docs/fuzzing.md).
//
// The first byte picks the file's extension (assimp picks its reader by it, then by the
// content), whether the scenario is loaded too (one input in four) and whether the hull or
// the payload names the file there; the rest is the file. Besides
// "no crash, no leak, no undefined behaviour" every input keeps the promises of
// hull_mesh.h and scenarios/README.md (Mesh files):
//   - ReadClosedMesh throws MeshError, whose what() is "PATH: FAULT", or gives a closed,
//     oriented surface (ClosedSurfaceFault empty) of at most kMaxMeshTriangles triangles
//     enclosing a positive volume;
//   - the scenario naming the file loads, or fails with one-line FILE:LINE:COLUMN
//     diagnostics, never an "internal error"; a mesh ReadClosedMesh refuses never loads.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "hydro/hull_mesh.h"
#include "scenario/scenario_loader.h"

namespace {

[[noreturn]] void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "mesh_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// one file per extension, in a folder of this process's own
const std::string& Folder() {
  static const std::string dir = [] {
    std::string pattern = "/tmp/heavesim_mesh_fuzz_XXXXXX";
    if (!mkdtemp(pattern.data())) Fail("mkdtemp", pattern);
    return pattern;
  }();
  return dir;
}

}  // namespace

// assimp (the system library, not instrumented) leaks part of a scene when one of its
// readers throws half-way through a file; LeakSanitizer still watches HeaveSim's own code
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so\n"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".stl", ".off", ".ply", ".gltf", ".glb", ".dae", ".3ds"};
  const unsigned selector = data[0];
  const std::string path = Folder() + "/mesh" + kExtensions[selector % 8];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }

  bool refused = false;
  try {
    const heavesim::HullMesh mesh = heavesim::ReadClosedMesh(path);
    if (mesh.triangles.empty() || mesh.triangles.size() > heavesim::kMaxMeshTriangles)
      Fail("a mesh outside the triangle bound", std::to_string(mesh.triangles.size()));
    const std::string fault = heavesim::ClosedSurfaceFault(mesh);
    if (!fault.empty()) Fail("an accepted mesh that is no closed surface", fault);
    if (!(heavesim::ComputeVolume(mesh).volume_m3 > 0.0)) Fail("an accepted mesh without volume", "");
  } catch (const heavesim::MeshError& e) {
    refused = true;
    if (std::string(e.what()) != path + ": " + e.fault()) Fail("MeshError's what() is not PATH: FAULT", e.what());
    if (e.fault().empty()) Fail("MeshError without a fault", e.what());
  }

  // the same file named by a scenario, for one input in four: assimp's OBJ reader zeroes
  // 16 MB buffers per read, under ASan most of an execution's time
  if ((selector / 16) % 4 != 0) return 0;
  const bool hull = (selector / 8) % 2 == 0;
  const std::string yaml = hull ? "hull:\n  mesh: " + path + "\n  mass_kg: 1\n"
                                : "payload:\n  shape: mesh\n  mesh: " + path + "\n";
  const heavesim::ScenarioLoad load = heavesim::LoadScenarioFromString(yaml, Folder() + "/fuzz.yaml");
  if (refused && load.ok()) Fail("a scenario loads with a mesh ReadClosedMesh refuses", yaml);
  if (!load.ok() && load.errors.empty()) Fail("a failed load without a diagnostic", yaml);
  for (const heavesim::Diagnostic& d : load.errors) {
    const std::string line = d.Format();
    if (d.file.empty() || d.line < 1 || d.column < 1) Fail("diagnostic without a position", line);
    if (line.find_first_of("\n\r") != std::string::npos) Fail("diagnostic over several lines", line);
    if (d.message.rfind("internal error", 0) == 0) Fail("internal error", line);
  }
  return 0;
}
