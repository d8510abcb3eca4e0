// Section analyses may run on several threads at once (parametric studies, sweeps): the BLAS
// under CHOLMOD is not thread-safe, so the solver serializes its factorizations and solves.
// Without that, concurrent analyses failed or returned wrong stiffnesses silently.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "rota/input/case_file.hpp"
#include "rota/section/section_mesh.hpp"
#include "rota/section/section_solver.hpp"

using namespace rota::section;

TEST(SectionThreads, ConcurrentAnalysesGiveTheSerialResult) {
  const rota::input::Case c = rota::input::load_case(std::string(ROTA_EXAMPLES) + "/chandra_cus15.yaml");
  const SectionMesh mesh = build_section_mesh(c.sections.at(0), c.materials);
  const Matrix6 ref = analyze_section(mesh).stiffness;
  constexpr int kThreads = 3, kRuns = 6;
  std::vector<Matrix6> out(kThreads * kRuns, Matrix6::Zero());
  std::vector<int> failed(kThreads * kRuns, 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&, t] {
      for (int r = 0; r < kRuns; ++r) try {
          out[t * kRuns + r] = analyze_section(mesh).stiffness;
        } catch (...) {
          failed[t * kRuns + r] = 1;
        }
    });
  for (auto& th : pool) th.join();
  for (int i = 0; i < kThreads * kRuns; ++i) {
    EXPECT_EQ(failed[i], 0) << "run " << i;
    // round-off only (the factorization's summation order may differ between runs: 1e-14 seen)
    EXPECT_LT((out[i] - ref).cwiseAbs().maxCoeff(), 1e-12 * ref.cwiseAbs().maxCoeff()) << "run " << i;
  }
}
