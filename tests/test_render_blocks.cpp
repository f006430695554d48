// The ray casters' empty-space blocks (lib/src/render/block_range.hpp): every value f̃ takes in a
// block, the points beyond the volume's faces included, lies in the block's range, against the
// reconstruction itself; the coarse level takes a state only where all its blocks share it; and
// a frame that skips on both levels is the same bits as one that skips nothing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "render/block_range.hpp"
#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::random_volume;


TEST_CASE("block ranges hold every value of f̃ in their block, beyond the faces too", "[render][blocks]") {
  for (const char* name : {"cc1", "cc3", "bcc1", "bcc3"}) {
    INFO(name);
    const Filter filter = Filter::parse(name);
    const Volume v = random_volume(filter.lattice(), 11);
    const detail::BlockRanges r = detail::block_ranges(v, filter, 2);
    Reconstructor reconstructor(context(), filter, v, KernelMethod::exact);
    // Points in every block, the blocks past the last samples included, at lattice coordinates
    // u ∈ [b·size, (b+1)·size]: most points beyond the faces read mirrored samples from further
    // inside than the face's own.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> in(0.0, 1.0);
    std::vector<Point> points;
    std::vector<std::size_t> block_of;
    for (int bz = 0; bz < r.blocks[2]; ++bz)
      for (int by = 0; by < r.blocks[1]; ++by)
        for (int bx = 0; bx < r.blocks[0]; ++bx)
          for (int n = 0; n < 24; ++n) {
            const std::array<int, 3> b{bx, by, bz};
            Point p;
            for (int a = 0; a < 3; ++a)
              p[a] = static_cast<float>(v.origin[a] + v.spacing * r.size * (b[a] + in(rng)));
            points.push_back(p);
            block_of.push_back((static_cast<std::size_t>(bz) * r.blocks[1] + by) * r.blocks[0] + bx);
          }
    const std::vector<float> values = reconstructor.values(points);
    std::size_t outside = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t b = block_of[i];
      if (values[i] < r.min[b] - r.margin || values[i] > r.max[b] + r.margin) ++outside;
    }
    CHECK(outside == 0);
  }
}

TEST_CASE("a coarse block takes the state its blocks share, and 0 where they differ", "[render][blocks]") {
  detail::BlockRanges r;
  r.size = 2;
  r.blocks = {9, 8, 5};  // x and z reach past whole coarse blocks of 4
  r.min.assign(9 * 8 * 5, 0.0f);
  r.max = r.min;
  auto at = [&](int x, int y, int z) { return (static_cast<std::size_t>(z) * r.blocks[1] + y) * r.blocks[0] + x; };
  std::vector<std::int8_t> states(r.count(), 1);
  states[at(5, 6, 1)] = 0;   // coarse block (1, 1, 0): one block to evaluate
  states[at(2, 1, 3)] = -1;  // coarse block (0, 0, 0): two signs
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 4; x < 8; ++x) states[at(x, y, z)] = -1;  // coarse block (1, 0, 0): all below
  const detail::CoarseBlocks c = detail::coarse_blocks(states, r, 4);
  REQUIRE(c.blocks == std::array<int, 3>{3, 2, 2});
  CHECK(c.size == 8);
  auto coarse = [&](int x, int y, int z) { return c.states[(static_cast<std::size_t>(z) * c.blocks[1] + y) * c.blocks[0] + x]; };
  CHECK(coarse(0, 0, 0) == 0);
  CHECK(coarse(1, 0, 0) == -1);
  CHECK(coarse(0, 1, 0) == 1);
  CHECK(coarse(1, 1, 0) == 0);
  for (int y = 0; y < 2; ++y) {
    CHECK(coarse(2, y, 0) == 0);  // past the grid in x
    for (int x = 0; x < 3; ++x) CHECK(coarse(x, y, 1) == 0);  // past the grid in z
  }
}

TEST_CASE("skipping on both levels leaves the frame's bits unchanged", "[render][blocks]") {
  // A narrow Gaussian at 40 samples a side: wide transparent (DVR) and one-signed (isosurface)
  // regions, so that whole coarse blocks are skipped, at every angle and jittered offset.
  for (const char* name : {"cc1", "bcc1", "bcc3"}) {
    INFO(name);
    const Filter filter = Filter::parse(name);
    const Volume v = sample_signal(context(), Signal::parse("gauss"), signal_grid(filter, 40));
    Renderer renderer(context(), filter, v, KernelMethod::automatic);
    Camera camera;
    camera.projection = Projection::orthographic;
    camera.position = {2.2, 1.4, 2.9};
    camera.up = {0.0, 1.0, 0.0};
    camera.view_height = 2.6;
    for (RenderMode mode : {RenderMode::dvr, RenderMode::isosurface}) {
      RenderOptions o;
      o.width = o.height = 48;
      o.mode = mode;
      o.iso_value = 0.5;
      o.transfer = TransferFunction::parse("0.3 0.2 0.3 1 0\n0.6 1 0.6 0.2 0.2\n1 1 1 1 0.6\n", "test");
      o.jitter_seed = 3;
      o.count_samples = true;
      RenderOptions unskipped = o;
      unskipped.empty_space_skipping = false;
      const RenderResult a = renderer.render(camera, o), b = renderer.render(camera, unskipped);
      CHECK(a.counts.samples_skipped > a.counts.samples_marched / 2);
      CHECK(b.counts.samples_skipped == 0);
      CHECK(a.color.pixels == b.color.pixels);
      CHECK(a.counts.samples_composited == b.counts.samples_composited);
    }
  }
}
