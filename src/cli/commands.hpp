// Subcommands of the auvplan tool and its documented exit codes (docs/cli.md).
#pragma once

#include <string>

#include "auvplan/error.hpp"

namespace auvplan::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2;        // bad command line or option value
inline constexpr int kExitInput = 3;        // bad input file or scenario
inline constexpr int kExitInfeasible = 4;   // no feasible route found / a verdict refuted
inline constexpr int kExitOutput = 5;       // could not write the output files
inline constexpr int kExitEnvironment = 6;  // floating-point self-test failed
inline constexpr int kExitIncomplete = 7;   // a sweep ended with jobs failed or not run (resume to finish)
inline constexpr int kExitInternal = 70;    // a bug in auvplan

int run(int argc, char** argv);

// The exit code for an error coming back from the library.
int exit_code_for(const Error& error) noexcept;
// Prints "auvplan: <error line>" on stderr and returns exit_code_for(error).
int report(const Error& error);

}  // namespace auvplan::cli
