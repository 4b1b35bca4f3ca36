// ghostExchange [OUTPUT.dat]: what a parallel run's messages cost, on the ranks mpirun gives it
// (mpirun -np 2: loopback), for the projection past two cores (docs/performance.md). Each of the
// two ranks sends the other G ghosts' states and receives as many, as Domain::updateGhosts does
// every step (9 doubles a ghost: position and the dashpots' velocities; MPI_Isend / MPI_Irecv /
// MPI_Waitall), for G from 0 to 65,536; and one MPI_Allreduce of two ints, the step's agreement
// (Domain::agree). Medians of 7 batches of repeats, in seconds per exchange.

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <vector>

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

/// Seconds per exchange of `ghosts` ghosts each way with rank `other`.
double exchange(int other, int ghosts) {
    std::vector<double> out(9 * static_cast<std::size_t>(ghosts), 1.0), in(out.size());
    int const repeats = std::max(20, 20000 / std::max(1, ghosts / 16));
    std::vector<double> batches;
    for (int b = 0; b < 7; ++b) {
        MPI_Barrier(MPI_COMM_WORLD);
        double const t0 = MPI_Wtime();
        for (int r = 0; r < repeats; ++r) {
            MPI_Request requests[2];
            MPI_Irecv(in.data(), static_cast<int>(in.size()), MPI_DOUBLE, other, 1, MPI_COMM_WORLD, &requests[0]);
            MPI_Isend(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, other, 1, MPI_COMM_WORLD, &requests[1]);
            MPI_Waitall(2, requests, MPI_STATUSES_IGNORE);
        }
        batches.push_back((MPI_Wtime() - t0) / repeats);
    }
    return median(batches);
}

double agreement() {
    std::vector<double> batches;
    int const repeats = 20000;
    for (int b = 0; b < 7; ++b) {
        MPI_Barrier(MPI_COMM_WORLD);
        double const t0 = MPI_Wtime();
        for (int r = 0; r < repeats; ++r) {
            int values[2] = {0, r & 1};
            MPI_Allreduce(MPI_IN_PLACE, values, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        }
        batches.push_back((MPI_Wtime() - t0) / repeats);
    }
    return median(batches);
}

}  // namespace

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (size != 2) {
        if (rank == 0) std::fprintf(stderr, "ghostExchange: run it on 2 ranks (mpirun -np 2)\n");
        MPI_Finalize();
        return 1;
    }
    int const other = 1 - rank;
    std::vector<std::pair<int, double>> rows;
    for (int ghosts : {0, 16, 64, 256, 1024, 4096, 16384, 65536}) rows.emplace_back(ghosts, exchange(other, ghosts));
    double const allreduce = agreement();
    if (rank == 0) {
        std::FILE* out = argc > 1 ? std::fopen(argv[1], "w") : stdout;
        if (out == nullptr) {
            std::perror(argv[1]);
            MPI_Abort(MPI_COMM_WORLD, 1);
        }
        std::fprintf(out, "# ghostExchange: one exchange of G ghosts each way between 2 ranks (9 doubles a ghost), s\n");
        std::fprintf(out, "# agreement (MPI_Allreduce of 2 ints): %.4g s\n", allreduce);
        std::fprintf(out, "# ghosts seconds\n");
        for (auto const& [g, t] : rows) std::fprintf(out, "%d %.4g\n", g, t);
        if (out != stdout) std::fclose(out);
    }
    MPI_Finalize();
    return 0;
}
