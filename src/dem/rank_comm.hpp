// SPDX-License-Identifier: MIT
// The collective operations a decomposed DEM run needs from its ranks, as plain bytes and
// numbers, so that the DEM layer does not depend on MPI (app/mpi_rank_comm.* implements it).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace chutewear {

/// One rank's view of the ranks of a run. Every call is collective: all ranks make it, in the
/// same order.
class RankComm {
 public:
  virtual ~RankComm() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// True on every rank when it is true on some rank.
  virtual bool any(bool local) = 0;
  virtual double max(double local) = 0;
  virtual double min(double local) = 0;
  /// Each value summed over the ranks, in place (one reduction for all of them).
  virtual void sum(std::span<std::uint64_t> values) = 0;
  /// Sends to[d] to rank d and returns what each rank sent to this one (from[s] from rank s).
  virtual std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& to) = 0;
  /// Sends to[d] to rank d and receives from[s] from rank s, sized by the caller to the bytes
  /// rank s sends this one (both sides know them, as the ghost lists tell), by messages between
  /// the ranks that have bytes for each other only: no count is exchanged, and ranks with
  /// nothing for each other do not wait on each other.
  virtual void exchange_sized(const std::vector<std::vector<char>>& to,
                              std::vector<std::vector<char>>& from) = 0;
  /// Every rank's bytes, in rank order, on every rank.
  virtual std::vector<char> all_gather(const std::vector<char>& local) = 0;
  /// Every rank's bytes, in rank order, on rank 0 (empty elsewhere).
  virtual std::vector<char> gather(const std::vector<char>& local) = 0;
  /// The shape of a Cartesian grid of size() boxes in 3 dimensions (MPI_Dims_create).
  virtual void grid_shape(int dims[3]) = 0;
};

}  // namespace chutewear
