// certimesh quality: the statistics of `stuff` for any mesh file certimesh can read.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/io/histogram_svg.hpp"
#include "meshers/io/mesh_io.hpp"

namespace certimesh::app {

void add_quality_command(CLI::App& app, Context& ctx) {
  struct Args {
    std::string file, json, histogram;
    double min_dihedral = -1, max_dihedral = 181;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("quality", "Quality statistics of a mesh file");
  c->add_option("file", a->file, "Mesh file (.vtu .mesh .msh .node/.ele .obj .stl .off)")->required();
  c->add_option("--json", a->json, "Write statistics as JSON ('-' for stdout)");
  c->add_option("--histogram", a->histogram, "Write a 2-degree dihedral histogram SVG");
  c->add_option("--min-dihedral", a->min_dihedral, "Exit 1 if any dihedral angle is below this (degrees)");
  c->add_option("--max-dihedral", a->max_dihedral, "Exit 1 if any dihedral angle is above this (degrees)");
  c->callback([a, &ctx]() {
    const TetMesh mesh = read_mesh(a->file);
    const MeshQuality q = measure_quality(mesh);
    nlohmann::json j = quality_to_json(q);
    j["file"] = a->file;
    if (!a->json.empty()) write_json_file(a->json, j.dump(2));
    if (!a->histogram.empty()) write_dihedral_histogram_svg(q, a->histogram, a->file);
    if (a->json != "-") std::printf("%s: \n%s", a->file.c_str(), quality_table(q).c_str());
    if (q.tetrahedra > 0 && (q.dihedral_deg.min < a->min_dihedral || q.dihedral_deg.max > a->max_dihedral)) ctx.exit_code = 1;
  });
}

}  // namespace certimesh::app
