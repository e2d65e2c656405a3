/// @file cmd_export.cpp
/// `navinspect export FILE.nav -o mesh.obj|mesh.gltf|mesh.glb`: the navmesh as a mesh to look
/// at in Blender or an engine, one object (OBJ) or node (glTF) per tile named
/// "tile_<x>_<z>_<layer>". The output is written atomically: a failure leaves no partial file.

#include <memory>

#include "commands.h"
#include "mesh_export.h"

namespace nav::cli {

namespace {

constexpr const char* kTool = "navinspect export";

enum class MeshFormat { Obj, Gltf, Glb };

struct ExportOptions {
  std::string path;
  std::string outputPath;
};

Result<MeshFormat> formatFor(const std::filesystem::path& output) {
  std::string extension = output.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".obj") return MeshFormat::Obj;
  if (extension == ".gltf") return MeshFormat::Gltf;
  if (extension == ".glb") return MeshFormat::Glb;
  return makeError(ErrorKind::InvalidInput, output.string() + ": unknown mesh format (use .obj, .gltf or .glb)");
}

int runExport(const ExportOptions& options) {
  Result<MeshFormat> format = formatFor(options.outputPath);
  if (!format.ok()) return fail(kTool, format.error());
  Result<LoadedNav> nav = loadNavWithTiles(options.path);
  if (!nav.ok()) return fail(kTool, nav.error());
  const std::vector<TileMesh> meshes = navmeshTriangles(nav.value());
  std::vector<uint8_t> bytes;
  if (format.value() == MeshFormat::Obj) {
    std::string text = writeObj(meshes, options.path);
    bytes.assign(text.begin(), text.end());
  } else {
    bytes = writeGltf(meshes, format.value() == MeshFormat::Glb);
  }
  if (Status s = writeFileAtomic(options.outputPath, bytes); !s.ok()) return fail(kTool, s.error());
  return kExitOk;
}

}  // namespace

Subcommand addExport(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand("export", "Write the navmesh as a mesh (OBJ, glTF or GLB), one object per tile");
  sub->add_option("file", options->path, "The .nav file")->required();
  sub->add_option("-o,--output", options->outputPath,
                  "Output mesh; the extension picks the format: .obj, .gltf (embedded buffer) or .glb")
      ->required();
  return {sub, [options] { return runExport(*options); }};
}

}  // namespace nav::cli
