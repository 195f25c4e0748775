// SPDX-License-Identifier: MIT
#include "app/mpi_rank_comm.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/error.hpp"

#ifdef CHUTEWEAR_HAVE_MPI
#include <mpi.h>
#endif

namespace chutewear::app {

int mpi_ranks_from_environment() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(var)) return std::max(1, std::atoi(v));
  return 1;
}

#ifdef CHUTEWEAR_HAVE_MPI

struct MpiRankComm::State {
  MPI_Comm cart = MPI_COMM_NULL;
  int dims[3] = {0, 0, 0};
  std::vector<MPI_Request> requests;  // of exchange_sized, kept between calls
};

MpiRankComm::MpiRankComm() : state_(std::make_unique<State>()) {
  if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw RunError("MPI_Init failed");
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Dims_create(size_, 3, state_->dims);
  const int periodic[3] = {0, 0, 0};
  // No reordering: rank r is box r of the DomainGrid (row-major, as MPI_Cart_rank numbers).
  MPI_Cart_create(MPI_COMM_WORLD, 3, state_->dims, periodic, 0, &state_->cart);
  MPI_Comm_rank(state_->cart, &rank_);
}

MpiRankComm::~MpiRankComm() {
  MPI_Comm_free(&state_->cart);
  MPI_Finalize();
}

bool MpiRankComm::any(bool local) {
  int in = local ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, state_->cart);
  return out != 0;
}

double MpiRankComm::max(double local) {
  double out = 0.0;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MAX, state_->cart);
  return out;
}

double MpiRankComm::min(double local) {
  double out = 0.0;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MIN, state_->cart);
  return out;
}

void MpiRankComm::sum(std::span<std::uint64_t> values) {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_UINT64_T, MPI_SUM,
                state_->cart);
}

namespace {

std::vector<int> displacements(const std::vector<int>& counts) {
  std::vector<int> at(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) at[r] = at[r - 1] + counts[r - 1];
  return at;
}

int count_of(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw RunError("an MPI message of " + std::to_string(bytes) + " bytes is over 2 GiB");
  return static_cast<int>(bytes);
}

}  // namespace

std::vector<std::vector<char>> MpiRankComm::exchange(const std::vector<std::vector<char>>& to) {
  const auto n = static_cast<std::size_t>(size_);
  std::vector<int> send_counts(n), recv_counts(n);
  std::vector<char> send;
  for (std::size_t d = 0; d < n; ++d) {
    send_counts[d] = count_of(to[d].size());
    send.insert(send.end(), to[d].begin(), to[d].end());
  }
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, state_->cart);
  const std::vector<int> send_at = displacements(send_counts), recv_at = displacements(recv_counts);
  std::vector<char> recv(static_cast<std::size_t>(recv_at.back() + recv_counts.back()));
  MPI_Alltoallv(send.data(), send_counts.data(), send_at.data(), MPI_CHAR, recv.data(),
                recv_counts.data(), recv_at.data(), MPI_CHAR, state_->cart);
  std::vector<std::vector<char>> from(n);
  for (std::size_t s = 0; s < n; ++s)
    from[s].assign(recv.begin() + recv_at[s], recv.begin() + recv_at[s] + recv_counts[s]);
  return from;
}

void MpiRankComm::exchange_sized(const std::vector<std::vector<char>>& to,
                                 std::vector<std::vector<char>>& from) {
  // One tag: the messages between two ranks match in the order they were sent (MPI's
  // non-overtaking rule), and every rank makes these calls in the same order.
  constexpr int tag = 18;
  std::vector<MPI_Request>& requests = state_->requests;
  requests.assign(from.size() + to.size(), MPI_REQUEST_NULL);
  for (std::size_t s = 0; s < from.size(); ++s)
    if (!from[s].empty())
      MPI_Irecv(from[s].data(), count_of(from[s].size()), MPI_CHAR, static_cast<int>(s), tag,
                state_->cart, &requests[s]);
  for (std::size_t d = 0; d < to.size(); ++d)
    if (!to[d].empty())
      MPI_Isend(to[d].data(), count_of(to[d].size()), MPI_CHAR, static_cast<int>(d), tag,
                state_->cart, &requests[from.size() + d]);
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

std::vector<char> MpiRankComm::all_gather(const std::vector<char>& local) {
  const int mine = count_of(local.size());
  std::vector<int> counts(static_cast<std::size_t>(size_));
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, state_->cart);
  const std::vector<int> at = displacements(counts);
  std::vector<char> all(static_cast<std::size_t>(at.back() + counts.back()));
  MPI_Allgatherv(local.data(), mine, MPI_CHAR, all.data(), counts.data(), at.data(), MPI_CHAR,
                 state_->cart);
  return all;
}

std::vector<char> MpiRankComm::gather(const std::vector<char>& local) {
  const int mine = count_of(local.size());
  std::vector<int> counts(static_cast<std::size_t>(size_));
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, state_->cart);
  std::vector<char> all;
  std::vector<int> at;
  if (rank_ == 0) {
    at = displacements(counts);
    all.resize(static_cast<std::size_t>(at.back() + counts.back()));
  }
  MPI_Gatherv(local.data(), mine, MPI_CHAR, all.data(), counts.data(), at.data(), MPI_CHAR, 0,
              state_->cart);
  return all;
}

void MpiRankComm::grid_shape(int dims[3]) {
  for (int d = 0; d < 3; ++d) dims[d] = state_->dims[d];
}

void MpiRankComm::abort(int code) {
  MPI_Abort(state_->cart, code);
  std::exit(code);
}

#else

struct MpiRankComm::State {};

MpiRankComm::MpiRankComm() {
  throw InputError(
      "this chutewear was built without MPI (install libopenmpi-dev and rebuild) but was "
      "started by mpirun with more than one rank");
}
MpiRankComm::~MpiRankComm() = default;
bool MpiRankComm::any(bool local) {
  return local;
}
double MpiRankComm::max(double local) {
  return local;
}
double MpiRankComm::min(double local) {
  return local;
}
void MpiRankComm::sum(std::span<std::uint64_t>) {}
std::vector<std::vector<char>> MpiRankComm::exchange(const std::vector<std::vector<char>>& to) {
  return to;
}
void MpiRankComm::exchange_sized(const std::vector<std::vector<char>>& to,
                                 std::vector<std::vector<char>>& from) {
  from = to;
}
std::vector<char> MpiRankComm::all_gather(const std::vector<char>& local) {
  return local;
}
std::vector<char> MpiRankComm::gather(const std::vector<char>& local) {
  return local;
}
void MpiRankComm::grid_shape(int dims[3]) {
  dims[0] = dims[1] = dims[2] = 1;
}
void MpiRankComm::abort(int code) {
  std::exit(code);
}

#endif

}  // namespace chutewear::app
