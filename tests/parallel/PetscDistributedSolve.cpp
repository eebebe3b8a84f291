// The distributed pressure solve (PETSc over Communicator::world()): every rank builds the
// same whole system, keeps its share of it as a process of a parallel run would (its owned
// rows and the halo columns of the other ranks' unknowns, in a local numbering of its own),
// solves together with the others, and must find the serial direct solver's solution on its
// rows, with the same iterations and residual on every rank. Blocks of consecutive unknowns
// and unknowns dealt out in turn (each rank's rows then couple to the other's throughout),
// each with a local order unlike the global one, a halo row and a dropped column (global
// index -1) that must be ignored. Run on one process (a trivial partition) and, by ctest,
// on two.

#include "../numerics/PressureColumn.hpp"

#include "numerics/pressure/PressureSolver.hpp"
#include "parallel/Communicator.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#ifdef MPS_HAVE_PETSC

using namespace mps;
using namespace mps::numerics;
using parallel::Communicator;

namespace {

// The 2D 5-point Laplacian on side x side nodes, negated as the pressure matrix is (A
// negative definite): -4 on the diagonal, 1 to each neighbour; the boundary nodes are
// Dirichlet rows (-1 on the diagonal) whose values the interior rows take into b, so that
// A stays symmetric.
struct System {
    SparseMatrix A;
    DenseVector b;
};

System laplacian(int side)
{
    const auto node = [side](int i, int j) { return j * side + i; };
    const auto boundary = [side](int i, int j) { return i == 0 || j == 0 || i == side - 1 || j == side - 1; };
    const auto dirichlet = [side](int i, int j) { return 1.0 + 0.5 * i / side - 0.25 * j / side; };
    const int n = side * side;
    std::vector<Eigen::Triplet<scalar>> entries;
    DenseVector b(n);
    for (int j = 0; j < side; ++j) {
        for (int i = 0; i < side; ++i) {
            const int row = node(i, j);
            if (boundary(i, j)) {
                entries.emplace_back(row, row, -1.0);
                b[row] = -dirichlet(i, j);
                continue;
            }
            entries.emplace_back(row, row, -4.0);
            b[row] = 0.01 * std::sin(0.3 * i + 0.7 * j);  // a source, h^2 f
            for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
                if (boundary(i + di, j + dj)) {
                    b[row] -= dirichlet(i + di, j + dj);
                } else {
                    entries.emplace_back(row, node(i + di, j + dj), 1.0);
                }
            }
        }
    }
    System system{SparseMatrix(n, n), b};
    system.A.setFromTriplets(entries.begin(), entries.end());
    system.A.makeCompressed();
    return system;
}

System pressureColumn(const std::string& wallBoundary)
{
    const test::Column column(24, 20);
    const PressureSystem pressure = column.assemble(wallBoundary);
    return {pressure.matrix, pressure.source};
}

// What one rank holds of the whole system.
struct Share {
    SparseMatrix A;
    DenseVector b;
    DenseVector x;
    UnknownPartition partition;
    std::vector<Eigen::Index> unknownOf;  // per owned row: the whole system's unknown
};

// Rank r owns the unknowns u with ownerOf(u) == r. The distributed system numbers them
// rank by rank, each rank's in increasing u; locally a rank holds its owned unknowns in
// decreasing u (so that the local order is not the global one), then the halo (the
// unknowns of other ranks its rows reach) in decreasing u, then one column that is no
// unknown (global index -1) with entries the solve must drop. Its rows beyond the owned
// ones (the halo's) hold values the solve must ignore.
Share share(const System& whole, const std::vector<int>& ownerOf, const Communicator& comm)
{
    const auto n = static_cast<Eigen::Index>(ownerOf.size());
    std::vector<std::int64_t> globalOf(ownerOf.size());
    std::int64_t next = 0;
    for (int r = 0; r < comm.size(); ++r) {
        for (Eigen::Index u = 0; u < n; ++u) {
            if (ownerOf[u] == r) {
                globalOf[u] = next++;
            }
        }
    }
    Share mine;
    std::map<Eigen::Index, int> localOf;
    for (Eigen::Index u = n - 1; u >= 0; --u) {
        if (ownerOf[u] == comm.rank()) {
            localOf[u] = static_cast<int>(mine.unknownOf.size());
            mine.unknownOf.push_back(u);
        }
    }
    const std::size_t owned = mine.unknownOf.size();
    std::vector<Eigen::Index> halo;
    for (const Eigen::Index u : mine.unknownOf) {
        for (SparseMatrix::InnerIterator it(whole.A, u); it; ++it) {
            if (ownerOf[it.col()] != comm.rank()) {
                halo.push_back(it.col());
            }
        }
    }
    std::sort(halo.begin(), halo.end(), std::greater<>());
    halo.erase(std::unique(halo.begin(), halo.end()), halo.end());
    for (std::size_t h = 0; h < halo.size(); ++h) {
        localOf[halo[h]] = static_cast<int>(owned + h);
    }
    const auto local = static_cast<int>(owned + halo.size() + 1);
    const int dropped = local - 1;

    mine.partition.communicator = &comm;
    mine.partition.ownedRows = owned;
    mine.partition.globalRows = static_cast<std::int64_t>(n);
    mine.partition.globalIndex.assign(static_cast<std::size_t>(local), -1);
    for (const auto& [u, l] : localOf) {
        mine.partition.globalIndex[static_cast<std::size_t>(l)] = globalOf[static_cast<std::size_t>(u)];
    }
    std::vector<Eigen::Triplet<scalar>> entries;
    mine.b = DenseVector::Constant(local, 1e30);
    for (std::size_t i = 0; i < owned; ++i) {
        const Eigen::Index u = mine.unknownOf[i];
        for (SparseMatrix::InnerIterator it(whole.A, u); it; ++it) {
            entries.emplace_back(static_cast<int>(i), localOf.at(it.col()), it.value());
        }
        if (i % 3 == 0) {
            entries.emplace_back(static_cast<int>(i), dropped, 1e3);
        }
        mine.b[static_cast<Eigen::Index>(i)] = whole.b[u];
    }
    for (int l = static_cast<int>(owned); l < local; ++l) {
        entries.emplace_back(l, l, 7.0);
        entries.emplace_back(l, 0, -1e20);
    }
    mine.A = SparseMatrix(local, local);
    mine.A.setFromTriplets(entries.begin(), entries.end());
    mine.A.makeCompressed();
    mine.x = DenseVector::Constant(local, -5.0);  // the halo's guesses are not the solve's
    mine.x.head(static_cast<Eigen::Index>(owned)).setZero();
    return mine;
}

// Unknowns in blocks (rank r the r-th of `size` consecutive runs) or dealt out in turn.
std::vector<int> owners(Eigen::Index n, int size, bool blocks)
{
    std::vector<int> ownerOf(static_cast<std::size_t>(n));
    for (Eigen::Index u = 0; u < n; ++u) {
        ownerOf[static_cast<std::size_t>(u)] = blocks ? static_cast<int>(u * size / n) : static_cast<int>(u % size);
    }
    return ownerOf;
}

std::unique_ptr<PressureSolver> makeSolver(const std::string& entries, bool symmetric)
{
    const Dictionary pressure = Dictionary::parse(entries, "mpsSolution.pressure");
    return PressureSolver::New(pressure, PressureSolverSettings::read(pressure), symmetric);
}

} // namespace

TEST_CASE("the distributed PETSc solve gives every rank the serial solution on its rows", "[parallel][petsc]")
{
    const Communicator& comm = Communicator::world();
    const std::string matrix = GENERATE(as<std::string>{}, "laplacian", "dummyParticles", "neumann");
    const bool blocks = GENERATE(true, false);
    const std::string preconditioner = GENERATE(as<std::string>{}, "BoomerAMG", "GAMG", "jacobi", "twoLevel");
    CAPTURE(comm.rank(), comm.size(), matrix, blocks, preconditioner);

    const bool symmetric = matrix != "neumann";
    if (preconditioner == "twoLevel" && !symmetric) {
        return;  // a preconditioner for conjugate gradients, on the symmetric matrix only
    }
    const System whole = matrix == "laplacian" ? laplacian(24) : pressureColumn(matrix);
    DenseVector serial = DenseVector::Zero(whole.b.size());
    REQUIRE(makeSolver(symmetric ? "solver CHOLMOD;" : "solver UMFPACK;", symmetric)
                ->solve(whole.A, whole.b, serial)
                .converged);

    Share mine = share(whole, owners(whole.b.size(), comm.size(), blocks), comm);
    const auto solver = makeSolver("solver PETSc; preconditioner " + preconditioner + "; tolerance 1e-12; maxIter 2000;",
                                   symmetric);
    REQUIRE(solver->distributed());
    const SolveResult result = solver->solve(mine.A, mine.b, mine.x, mine.partition);
    CAPTURE(result.iterations, result.residual);
    CHECK(result.converged);
    CHECK(result.residual <= 1e-12);

    scalar error = 0;
    for (std::size_t i = 0; i < mine.unknownOf.size(); ++i) {
        error = std::max(error, std::abs(mine.x[static_cast<Eigen::Index>(i)] - serial[mine.unknownOf[i]]));
    }
    CHECK(error <= 1e-8 * serial.lpNorm<Eigen::Infinity>());
    // The halo's entries are not the solve's to change.
    for (Eigen::Index l = static_cast<Eigen::Index>(mine.unknownOf.size()); l < mine.x.size(); ++l) {
        CHECK(mine.x[l] == -5.0);
    }
    // One result for the whole system.
    const std::vector<std::int64_t> iterations = comm.allGather(result.iterations);
    CHECK(std::all_of(iterations.begin(), iterations.end(), [&](std::int64_t i) { return i == result.iterations; }));
    CHECK(comm.max(result.residual) == result.residual);
    CHECK(-comm.max(-result.residual) == result.residual);
    CHECK(comm.sum(std::int64_t{result.converged}) == comm.size());

    // Warm-started from the solution, the solve has nothing left to do.
    const SolveResult again = solver->solve(mine.A, mine.b, mine.x, mine.partition);
    CHECK(again.converged);
    CHECK(again.iterations <= 1);
}

TEST_CASE("a share that does not fit the whole system is an error on every rank", "[parallel][petsc]")
{
    const Communicator& comm = Communicator::world();
    const System whole = laplacian(8);
    const auto solver = makeSolver("solver PETSc; preconditioner jacobi;", true);
    {
        Share mine = share(whole, owners(whole.b.size(), comm.size(), true), comm);
        mine.partition.globalRows += 1;
        CHECK_THROWS_WITH(solver->solve(mine.A, mine.b, mine.x, mine.partition),
                          "PETSc pressure solve: the processes own 64 rows of a system of 65");
    }
    {
        // Rank 0 claims a row of the last rank's block; the others learn that it did.
        Share mine = share(whole, owners(whole.b.size(), comm.size(), true), comm);
        if (comm.master()) {
            mine.partition.globalIndex[0] = 63;
            mine.partition.globalIndex[1] = 63;
        }
        CHECK_THROWS_WITH(solver->solve(mine.A, mine.b, mine.x, mine.partition),
                          comm.master() ? Catch::Contains("rank 0: owned unknown") : Catch::Contains("another process"));
    }
    // And the solver still works afterwards.
    Share mine = share(whole, owners(whole.b.size(), comm.size(), false), comm);
    CHECK(solver->solve(mine.A, mine.b, mine.x, mine.partition).converged);
}

TEST_CASE("a solver that runs on one process refuses a distributed solve", "[parallel][petsc]")
{
    const Communicator& comm = Communicator::world();
    const System whole = laplacian(6);
    Share mine = share(whole, owners(whole.b.size(), comm.size(), true), comm);
    const auto pcg = makeSolver("solver PCG;", true);
    CHECK_FALSE(pcg->distributed());
    CHECK_THROWS_WITH(pcg->solve(mine.A, mine.b, mine.x, mine.partition), Catch::Contains("runs on one process only"));
}

#endif
