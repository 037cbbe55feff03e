// The `poroheart` command line: run a scene, check it, list the models.
// Exit codes: 0 success, 1 internal error, 2 bad input, 3 the solve failed, 4 stopped early by a
// signal or the wall-time limit (continue with --restart).
#include <petscsys.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/single_process_mpi.hpp"

namespace {

const char* kUsage = R"(poroheart — finite-element simulator of the contracting, perfused heart

usage:
  poroheart run CONFIG [-o DIR] [--set KEY.PATH=VALUE ...] [--quiet] [--overwrite | --restart DIR]
                [--max-wall-time DURATION]
  poroheart check CONFIG [--set KEY.PATH=VALUE ...]
  poroheart models [--describe NAME]
  poroheart fibers MESH --from SOURCE [KEY=VALUE ...] -o OUT.vtu
  poroheart cell MODEL [--integrator NAME] [--dt S] [--t-end S] [--stimulus A,START,DUR[,PERIOD]]
                 [--set NAME=VALUE ...] [--input Vm=MV | --input Ca_i=UM | --chain IONIC] [-o TRACE.csv]
  poroheart --help | --version

  run      solves the scene in CONFIG (YAML) and writes DIR/<name>.pvd + VTU files,
           DIR/probes.csv and DIR/summary.json (DIR: -o, else output.directory); a previous
           run in DIR is replaced only with --overwrite; --restart DIR continues the run from
           the newest DIR/checkpoint_<step>.h5 (config: checkpoint: {every: N} steps);
           SIGTERM, SIGINT or SIGUSR1 (or --max-wall-time 2h, config checkpoint.max_wall_time,
           reached) stops the run after its current step with a checkpoint and exit code 4;
           a second signal stops it at once
  check    validates CONFIG and its files without solving; prints what would be built
  models   lists the registered models of every family, or describes one
  fibers   computes a fiber field on MESH once and writes it with the mesh (ParaView glyphs);
           SOURCE: ellipsoid | ldrb (rules), FILE.vtu, FILE.lon, or a NIfTI DTI image;
           KEY=VALUE: the keys of a scene's fibers block (e.g. endo=[lv,rv] epi=epi base=base)
  cell     runs one cell of an activation model (chained after an ionic model with --chain);
           writes t, every state and the tension per step, prints the last beat's APD90;
           --integrator rush_larsen (default), forward_euler, backward_euler or cvode
           (--rtol, --atol); --substeps N steps per --dt; stimulus in uA/uF, times in s

exit codes: 0 success, 1 internal error, 2 bad input, 3 the solve failed,
            4 stopped early (signal or wall-time limit; continue with --restart DIR)
units: mm, kPa, s, kg/mm^3
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("poroheart %s\n", PORO_VERSION);
    return 0;
  }
  // PETSc reads no options from our command line: solver options come from the config.
  const poroheart::SingleProcessMpi single_process;  // outlives PetscFinalize below
  if (PetscInitializeNoArguments()) {
    std::fprintf(stderr, "poroheart: PETSc failed to initialise\n");
    return 1;
  }
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  int code = 0;
  try {
    code = poroheart::dispatch(args);
  } catch (const poroheart::InputError& e) {
    if (rank == 0) std::fprintf(stderr, "poroheart: error: %s\n", e.what());
    code = 2;
  } catch (const poroheart::SolveError& e) {
    if (rank == 0) std::fprintf(stderr, "poroheart: the solve failed: %s\n", e.what());
    code = 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poroheart: internal error: %s\n", e.what());
    code = 1;
  }
  PetscFinalize();
  return code;
}
