// nhmd check OUTPUT [--target T --tool S] [--json FILE|-] [--violations FILE] [--validity RULE] [--max-offenders N|all] [--quiet]: runs the
// independent oracles of reference/ (validity, conformity, overlap; insertion with T and S).
// Built only with the reference library (NHMD_HAVE_REFERENCE).
#ifdef NHMD_HAVE_REFERENCE
#include <iostream>
#include <memory>

#include "cli/check_options.hpp"
#include "cli/check_tolerance.hpp"
#include "cli/check_outputs.hpp"
#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "reference/check.hpp"

namespace nhmd::cli {

Command add_check(CLI::App& root) {
  auto* app = root.add_subcommand(
      "check", "Check a mesh with the independent oracles (CGAL, TetGen): validity, conformity, overlap; "
               "with --target and --tool also the guarantees of an insertion. Exit 0 pass, 1 violations");
  struct Args {
    std::string output, target, tool, json, violations, validity = "whole-cell", max_offenders;
    bool quiet = false, timings = false;
    CLI::Option* max_offenders_given = nullptr;
    ToleranceArgs tolerance;
  };
  auto a = std::make_shared<Args>();
  app->add_option("OUTPUT", a->output, "Mesh to check (any format nhmd reads)")->required();
  app->add_option("--target", a->target, "Target mesh the OUTPUT was inserted into (needs --tool)");
  app->add_option("--tool", a->tool, "Tool mesh inserted into the target (needs --target)");
  app->add_option("--json", a->json, "Write the full report as JSON to this file ('-': to stdout, the text then goes to stderr)");
  app->add_option("--violations", a->violations, "Write the offending cells/faces/nodes to this mesh (.vtu or .vtk)");
  app->add_option("--validity", a->validity,
                  "Validity rule: whole-cell (default: the Jacobian positive over each whole cell, exact) or "
                  "corners (Verdict's rule: every corner tet positive; a hex can fold inside and pass)")
      ->check(CLI::IsMember({"whole-cell", "corners"}));
  a->max_offenders_given = app->add_option("--max-offenders", a->max_offenders,
                  "Offenders kept per oracle, N or 'all' (default: the text shows 5, the JSON 100)");
  app->add_flag("--quiet", a->quiet, "No progress messages on stderr");
  app->add_flag("--timings", a->timings, "Seconds per oracle in the JSON (without, two runs give the same bytes)");
  add_tolerance_options(*app, a->tolerance);
  return {app, [a]() {
            if (a->target.empty() != a->tool.empty()) throw UsageError("check: --target and --tool go together");
            const CheckOutputs outputs{a->json, a->violations};
            validate_check_outputs(outputs);  // every option before any mesh is read
            const auto max = a->max_offenders_given->count() ? std::optional(a->max_offenders) : std::nullopt;
            ref::CheckOptions options = check_options(a->validity, max, a->quiet, a->timings);
            apply_tolerance(a->tolerance, options);
            const MeshArrays out = read_input(a->output);
            ref::CheckReport r;
            if (a->target.empty()) {
              r = ref::check_mesh(out, options);
            } else {
              const MeshArrays target = read_input(a->target);
              const MeshArrays tool = read_input(a->tool);
              r = ref::check_insertion_output(out, target, tool, options);
              r.inputs = {ref::describe_input("target", a->target, target), ref::describe_input("tool", a->tool, tool)};
            }
            r.inputs.insert(r.inputs.begin(), ref::describe_input("output", a->output, out));
            return finish_check(
                outputs, r.passed(), "check " + a->output + "\n" + ref::summary_text(r),
                [&] { return ref::to_json(r).dump(2) + "\n"; }, [&] { return ref::violations_mesh(out, r); });
          }};
}

}  // namespace nhmd::cli
#endif  // NHMD_HAVE_REFERENCE
