// A consumer of the installed nhmd package: reads a mesh, builds NHMD, runs the independent
// oracles and prints their report. check_mesh FILE [--json]; exit 0 pass, 1 violations, 2 bad input.
#include <cstring>
#include <iostream>
#include <nhmd/api.hpp>
#include <nhmd/reference/check.hpp>

int main(int argc, char** argv) {
  if (argc < 2) return std::cerr << "usage: check_mesh FILE [--json]\n", 3;
  try {
    const nhmd::MeshArrays mesh = nhmd::api::read_mesh(argv[1]);
    const nhmd::Nhmd structure = nhmd::api::build(mesh);
    std::cout << argv[1] << ": " << structure.num_nodes() << " nodes, " << structure.num_cells() << " cells, "
              << structure.topology_integers() << " NHMD integers\n";
    const nhmd::ref::CheckReport report = nhmd::ref::check_mesh(mesh);
    std::cout << (argc > 2 && !std::strcmp(argv[2], "--json") ? nhmd::ref::to_json(report).dump(2) + "\n"
                                                              : nhmd::ref::summary_text(report));
    return report.passed() ? 0 : 1;
  } catch (const nhmd::InputError& e) {
    return std::cerr << e.what() << "\n", 2;
  }
}
