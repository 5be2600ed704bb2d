#include <cstdio>
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "sph/errors.hpp"
#include "sph/meshless.hpp"
#include "sph/riemann.hpp"

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path&) {
        const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
        for (int faces = 0; faces < 2; ++faces)
            for (int N : {1000, 2000, 4000}) {
                sph::Model m = sph::meshless_model();
                m.meshless.faces = faces ? sph::Faces::kernel : sph::Faces::nearest;
                if (faces) m.cfl = 0.4;
                const auto start = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), N, sph::Layout::equal_mass), m);
                for (int plain = 0; plain < 2; ++plain) {
                    const sph::Run r = sph::run_meshless(start, m, {0.2}, {}, {}, plain ? sph::plain_meshless_steps() : sph::fast_meshless_steps());
                    std::printf("faces %d N %d plain %d: L1 %.4e steps %ld %.4f s %s\n", faces, N, plain, sph::l1_density_error(r.p, exact, r.t, -0.4, 0.4), r.steps, r.seconds, r.stopped ? r.stopped->c_str() : "");
                }
            }
    });
}
