// SPDX-License-Identifier: MIT
#include "app/fem_command.hpp"

#include "core/error.hpp"
#include "fem/fem_case.hpp"
#include "fem/fem_run.hpp"
#include "io/output_folder.hpp"

#include <cstdio>
#include <iostream>

namespace chutewear::app {

int run_fem_command(const std::string& case_path, const std::string& out_dir, bool quiet) {
  try {
    const fem::FemCase c = fem::read_fem_case(case_path);
    for (const std::string& w : c.warnings) std::cerr << "warning: " << w << '\n';
    const std::string dir = out_dir.empty() ? "results/" + c.name : out_dir;
    check_output_folder(dir);
    const fem::FemResult r = fem::solve_fem_case(c);
    const OutputFolderLock lock(dir);
    fem::write_fem_outputs(dir, c, r);
    if (!quiet) {
      for (const std::string& note : c.notes) std::printf("note: %s\n", note.c_str());
      const auto& s = r.solver;
      const auto& w = r.extremes.displacement_z;
      const auto& vm = r.extremes.von_mises;
      std::printf(
          "fem %s: %zu nodes, %d %s elements, %d DOFs (%d free), solver %s\n"
          "  assembly %.3f s, factorisation %.3f s, solve %.4f s, recovery %.3f s\n"
          "  max |u_z| %.6g m at (%.4g, %.4g, %.4g); max von Mises %.6g Pa at (%.4g, %.4g, %.4g)\n"
          "  written to %s\n",
          c.name.c_str(), c.mesh.nodes.size(), c.mesh.element_count(),
          std::string(fem::element_name(c.mesh.type)).c_str(), s.dofs, s.free_dofs,
          std::string(fem::solver_name(s.kind)).c_str(), s.assembly_seconds,
          s.factorisation_seconds, r.solve_seconds, r.recovery_seconds, std::abs(w.value),
          w.position.x(), w.position.y(), w.position.z(), vm.value, vm.position.x(),
          vm.position.y(), vm.position.z(), dir.c_str());
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace chutewear::app
