// The section solver called from several threads at once (a sweep analyses its points' sections
// in parallel) must give the serial result bit for bit. It did not while the METIS orderings of
// concurrent analyses shared METIS's process-wide random-number state (each then got another
// permutation: 1e-14 to 4e-13 of the stiffness, seen here in every run); on another thread alone
// it always did (section/dof_ordering.hpp, metis_lock).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "../test_support.hpp"

using namespace rota;
using namespace rota::section;

namespace {

const Material kAS4 = Material::orthotropic("as4", 20.59e6, 1.42e6, 1.42e6, 0.87e6, 0.87e6, 0.696e6, 0.30, 0.30,
                                            0.34, 1.44e-4);

SectionMesh box(double angle) {
  SectionSpec spec;
  spec.name = "box";
  BoxSpec g;
  g.width = 0.953;
  g.height = 0.530;
  g.top = g.bottom = g.left = g.right = Layup(6, Ply{"as4", 0.005, angle, {}});
  spec.geometry = g;
  return build_section_mesh(spec, {{"as4", kAS4}});
}

}  // namespace

TEST(SectionThreads, ConcurrentAnalysesGiveTheSerialResult) {
  std::vector<SectionMesh> meshes;
  for (double a : {0.0, 15.0, 30.0}) meshes.push_back(box(a));
  std::vector<SectionResult> ref;
  for (const auto& m : meshes) ref.push_back(analyze_section(m));
  constexpr int kThreads = 2, kRuns = 4;
  std::vector<int> wrong(kThreads, 0);
  std::vector<double> worst(kThreads, 0.0);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&, t] {
      for (int r = 0; r < kRuns; ++r) {
        const int k = (t + r) % int(meshes.size());
        const SectionResult s = analyze_section(meshes[std::size_t(k)]);
        const double d = (s.stiffness - ref[std::size_t(k)].stiffness).cwiseAbs().maxCoeff() /
                         ref[std::size_t(k)].stiffness.cwiseAbs().maxCoeff();
        if (d != 0.0) ++wrong[t];
        worst[t] = std::max(worst[t], d);
      }
    });
  for (auto& p : pool) p.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t << " worst " << worst[t];
}

TEST(SectionThreads, OneOtherThreadGivesTheSerialResult) {
  const SectionMesh m = box(15.0);
  const SectionResult ref = analyze_section(m);
  double d = -1;
  std::thread([&] {
    const SectionResult s = analyze_section(m);
    d = (s.stiffness - ref.stiffness).cwiseAbs().maxCoeff() / ref.stiffness.cwiseAbs().maxCoeff();
  }).join();
  EXPECT_EQ(d, 0.0);
}
