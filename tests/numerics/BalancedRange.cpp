// The threads' ranges of a masked particle loop: they cover every particle once, in order,
// and share the particles the mask admits equally.

#include "numerics/Parallel.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <cstdint>
#include <utility>
#include <vector>

using namespace mps::numerics;

TEST_CASE("balanced ranges cover the particles once and share the admitted ones equally", "[parallel]")
{
    const std::size_t count = 1000;
    std::vector<std::vector<std::uint8_t>> masks;
    masks.emplace_back(count, 1);  // every particle
    masks.emplace_back(count, 0);  // none
    std::vector<std::uint8_t> wallsFirst(count, 1);  // a generated case: walls, then fluid
    std::fill(wallsFirst.begin(), wallsFirst.begin() + 300, 0);
    masks.push_back(wallsFirst);
    std::vector<std::uint8_t> sparse(count, 0);  // fewer admitted particles than threads
    sparse[17] = 1;
    sparse[900] = 1;
    masks.push_back(sparse);
    for (const int threads : {1, 2, 3, 4}) {
        for (std::size_t m = 0; m < masks.size(); ++m) {
            CAPTURE(threads, m);
            const Mask mask(masks[m]);
            std::vector<std::pair<std::ptrdiff_t, std::ptrdiff_t>> ranges(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
            {
                ranges[static_cast<std::size_t>(omp_get_thread_num())] =
                    balancedRange(static_cast<std::ptrdiff_t>(count), mask);
            }
            std::ptrdiff_t total = 0;
            for (const auto flag : masks[m]) {
                total += flag;
            }
            std::ptrdiff_t next = 0;
            for (const auto& [begin, end] : ranges) {
                CHECK(begin == next);  // contiguous, in thread order, no gap or overlap
                CHECK(end >= begin);
                std::ptrdiff_t admitted = 0;
                for (std::ptrdiff_t i = begin; i < end; ++i) {
                    admitted += mask[i];
                }
                CHECK(admitted * threads >= total - threads);  // an equal share, to one particle
                CHECK(admitted * threads <= total + threads);
                next = end;
            }
            CHECK(next == static_cast<std::ptrdiff_t>(count));
        }
    }
}
