// The CPPN encoding (docs/develop.md, "CPPN encoding"): its fixed topology, the cells it paints and
// the one piece it keeps.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "develop/cppn_body.h"
#include "develop/encoding.h"
#include "develop/largest_component.h"
#include "develop/lattice.h"

namespace evovox::develop {
namespace {

CppnGenome zero_cppn() {
  CppnGenome g;
  g.fill(0.0);
  return g;
}

// Hidden node 3 of each layer is linear: x -> layer 1 node 3 -> layer 2 node 3 carries x through.
constexpr int kLinearNode = 3;
constexpr int kGaussianNode = 1;
static_assert(cppn_activation(kLinearNode) == Activation::Linear);
static_assert(cppn_activation(kGaussianNode) == Activation::Gaussian);

std::vector<double> random_cppn_genes(std::uint64_t seed) {
  Rng rng(seed);
  return random_genes(rng, Encoding::Cppn);
}

DevelopConfig cppn_config() {
  DevelopConfig c;
  c.encoding = Encoding::Cppn;
  return c;
}

TEST(CppnTopology, GeneCountIsOneUnitOfIncomingWeightsPerNode) {
  // 8 nodes x (4 inputs + bias), 8 x (8 + bias), 5 outputs x (8 + bias).
  EXPECT_EQ(kCppnGeneCount, 8 * 5 + 8 * 9 + 5 * 9);
  EXPECT_EQ(kCppnGeneCount, 157);
  EXPECT_EQ(gene_count(Encoding::Cppn), 157);
  EXPECT_EQ(gene_count(Encoding::Developmental), 245);
  EXPECT_EQ(cppn_weight_index(1, 0, 0), 40);
  EXPECT_EQ(cppn_weight_index(2, 0, 0), 112);
  EXPECT_EQ(cppn_weight_index(2, kCppnOutputs - 1, kCppnHidden), kCppnGeneCount - 1);
}

TEST(CppnTopology, InputsSpanMinusOneToOne) {
  const CppnInputs corner = cppn_inputs(0, 0, 0, 11), centre = cppn_inputs(5, 5, 5, 11);
  EXPECT_EQ(corner, (CppnInputs{-1.0, -1.0, -1.0, 1.0}));
  EXPECT_EQ(centre, (CppnInputs{0.0, 0.0, 0.0, -1.0}));
  EXPECT_NEAR(cppn_inputs(10, 5, 5, 11)[kCppnD], 2.0 / std::sqrt(3.0) - 1.0, 1e-15);
}

TEST(Cppn, SameGenesPaintTheSameBody) {
  const std::vector<double> genes = random_cppn_genes(7);
  const Body a = develop_body(genes, cppn_config());
  EXPECT_FALSE(a.cells.empty());
  EXPECT_EQ(a, develop_body(random_cppn_genes(7), cppn_config()));
  EXPECT_NE(body_hash(a), body_hash(develop_body(random_cppn_genes(8), cppn_config())));
}

TEST(Cppn, GenomeWithoutXWeightsPaintsAnXMirroredBody) {
  int mirrored = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    CppnGenome g = cppn_genome_from_genes(random_cppn_genes(seed), "test");
    for (int node = 0; node < kCppnHidden; ++node) g[cppn_weight_index(0, node, kCppnX)] = 0.0;
    const Body body = cppn_body(g, 11);
    std::set<std::tuple<int, int, int, int>> cells;
    for (const RobotCell& c : body.cells) cells.insert({c.x, c.y, c.z, c.material});
    for (const RobotCell& c : body.cells) {
      EXPECT_TRUE(cells.count({10 - c.x, c.y, c.z, c.material})) << "seed " << seed;
    }
    mirrored += body.cells.size() > 1 ? 1 : 0;
  }
  EXPECT_GE(mirrored, 5);  // the check saw real bodies, not only empty ones
}

TEST(Cppn, ACellIsPresentOnlyWhenPresenceIsAboveZero) {
  CppnGenome g = zero_cppn();
  EXPECT_TRUE(cppn_body(g, 11).cells.empty());                  // presence exactly 0 everywhere: no voxel
  g[cppn_weight_index(2, kCppnPresence, kCppnHidden)] = 1e-12;  // presence bias just above 0
  EXPECT_EQ(cppn_body(g, 11).cells.size(), 11u * 11u * 11u);
  // presence = x: the cells with i > 5; the centre plane (x = 0) stays empty.
  g = zero_cppn();
  g[cppn_weight_index(0, kLinearNode, kCppnX)] = 1.0;
  g[cppn_weight_index(1, kLinearNode, kLinearNode)] = 1.0;
  g[cppn_weight_index(2, kCppnPresence, kLinearNode)] = 1.0;
  const Body body = cppn_body(g, 11);
  EXPECT_EQ(body.cells.size(), 5u * 11u * 11u);
  for (const RobotCell& c : body.cells) EXPECT_GT(c.x, 5);
}

TEST(Cppn, MaterialIsTheHighestScoreAndTheLowerIndexOnATie) {
  CppnOutputs out = {1.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(cppn_cell_material(out), kHardMuscle);
  out[1 + kBone] = 0.5;
  EXPECT_EQ(cppn_cell_material(out), kBone);
  out[1 + kSoftMuscle] = 0.5;
  EXPECT_EQ(cppn_cell_material(out), kSoftMuscle);
  out[kCppnPresence] = 0.0;
  EXPECT_EQ(cppn_cell_material(out), -1);
}

TEST(CppnValidity, OfTwoPaintedPiecesTheLargestIsKept) {
  const Body two{11, {{0, 0, 0, kBone}, {1, 0, 0, kBone}, {5, 5, 5, kHardMuscle}, {5, 6, 5, kFat}, {5, 7, 5, kFat}}};
  EXPECT_EQ(largest_component(two), (Body{11, {{5, 5, 5, kHardMuscle}, {5, 6, 5, kFat}, {5, 7, 5, kFat}}}));
  const Body tie{11, {{0, 0, 0, kBone}, {5, 5, 5, kHardMuscle}}};
  EXPECT_EQ(largest_component(tie), (Body{11, {{0, 0, 0, kBone}}}));
  EXPECT_TRUE(largest_component(Body{11, {}}).cells.empty());
}

TEST(CppnValidity, ABodyPaintedInTwoSlabsKeepsTheFirstAndIsOnePiece) {
  // presence = 0.7 - gaussian(x): present where |x| > 0.6, two slabs of 3 x 11 x 11 at the x faces.
  CppnGenome g = zero_cppn();
  g[cppn_weight_index(0, kGaussianNode, kCppnX)] = 1.0;
  g[cppn_weight_index(1, kLinearNode, kGaussianNode)] = 1.0;
  g[cppn_weight_index(2, kCppnPresence, kLinearNode)] = -1.0;
  g[cppn_weight_index(2, kCppnPresence, kCppnHidden)] = 0.7;
  EXPECT_EQ(paint_cppn(g, 11).cells.size(), 2u * 3u * 121u);
  const Body body = cppn_body(g, 11);
  EXPECT_EQ(body.cells.size(), 3u * 121u);
  for (const RobotCell& c : body.cells) EXPECT_LE(c.x, 2);
  EXPECT_EQ(check_validity(body), Validity::Valid);       // every score 0: hard muscle
  g[cppn_weight_index(2, 1 + kBone, kCppnHidden)] = 0.5;  // bone wins everywhere: no muscle
  EXPECT_EQ(check_validity(cppn_body(g, 11)), Validity::NoMuscle);
}

TEST(CppnValidity, RandomCppnBodiesAreOnePiece) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Body body = develop_body(random_cppn_genes(seed), cppn_config());
    if (body.cells.empty()) continue;
    Lattice lattice(11);
    for (const RobotCell& c : body.cells) lattice.set(lattice.index(c.x, c.y, c.z), c.material);
    EXPECT_EQ(lattice.component_count(), 1) << "seed " << seed;
  }
}

TEST(CppnValidity, RandomValidGenesReplaceInvalidOnes) {
  DevelopConfig config = cppn_config();
  Rng rng(3);
  const RandomGenes r = random_valid_genes(rng, config);
  EXPECT_EQ(r.genes.size(), 157u);
  EXPECT_EQ(check_validity(r.body), Validity::Valid);
  EXPECT_EQ(r.body, develop_body(r.genes, config));
  Rng again(3);
  for (int i = 1; i < r.attempts; ++i) {
    EXPECT_NE(check_validity(develop_body(random_genes(again, Encoding::Cppn), config)), Validity::Valid);
  }
  EXPECT_EQ(random_genes(again, Encoding::Cppn), r.genes);
}

TEST(CppnGenome, GenesOutsideTheRangeOrOfTheWrongCountAreRefused) {
  std::vector<double> genes(157, 0.0);
  EXPECT_NO_THROW(cppn_genome_from_genes(genes, "g.json"));
  genes[3] = 1.5;
  EXPECT_THROW(cppn_genome_from_genes(genes, "g.json"), InputError);
  genes.assign(245, 0.0);
  try {
    cppn_genome_from_genes(genes, "g.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "g.json: \"weights\" has 245 values, expected 157");
  }
}

}  // namespace
}  // namespace evovox::develop
