// SPDX-License-Identifier: MIT
// A case run over several ranks by spatial decomposition of its spheres (docs/mpi.md): every
// rank steps its own spheres and ghosts, rank 0 gathers them for the outputs. The results are
// bitwise those of the serial run.
#pragma once

#include <nlohmann/json.hpp>

#include "core/diagnostics.hpp"
#include "dem/rank_comm.hpp"
#include "io/case.hpp"
#include "run/case_runner.hpp"

namespace chutewear {

/// The fewest spheres a rank should own: below it the ghosts and messages cost more than the
/// contacts a rank saves.
inline constexpr std::size_t kMinSpheresPerRank = 50;

/// Throws InputError, naming the case file, the key and why, for what a decomposed run over
/// `ranks` ranks does not support (yet), and for a domain that cannot be cut into that many
/// boxes sensibly. Depends only on the case, so every rank refuses alike.
void check_decomposable(const Case& c, int ranks, const int dims[3]);

/// Runs the case over the ranks of `comm` (every rank calls it with the same case) and returns
/// the summary rank 0 wrote (empty elsewhere). Rank 0 alone writes the output folder.
nlohmann::json run_decomposed(Case& c, const RunOptions& options, Diagnostics& diag,
                              RankComm& comm);

}  // namespace chutewear
