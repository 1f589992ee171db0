#pragma once
// The one place where a program turns the project's typed errors into
// messages on stderr and distinct exit codes (README.md, "Exit codes"):
//   int main(int argc, char** argv) { return gr::program_main("cg", run, argc, argv); }
#include <cstdio>
#include <exception>

#include "common/errors.hpp"

namespace gr {

template <class Run>
int program_main(const char* program, Run&& run, int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return kExitBadInput;
  } catch (const InstabilityError& e) {
    // The message says what was kept (dem-run's driver knows whether a checkpoint exists).
    std::fprintf(stderr, "\n%s: UNSTABLE: %s\n", program, e.what());
    return kExitUnstable;
  } catch (const NoSteadyState& e) {
    std::fprintf(stderr, "%s: no steady state: %s\n", program, e.what());
    return kExitNoSteadyState;
  } catch (const NotConverged& e) {
    std::fprintf(stderr, "%s: not converged: %s\n", program, e.what());
    return kExitNotConverged;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s: I/O error: %s\n", program, e.what());
    return kExitIo;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return kExitInternal;
  }
}

}  // namespace gr
