#include "segmentation/WorkingGrid.h"

#include <algorithm>
#include <cmath>

#include "common/FaceNeighbours.h"
#include "common/Parallel.h"

namespace osteon::segmentation {
namespace {

VolumeGeometry finerGeometry(const VolumeGeometry& g, const Index3& factor) {
  VolumeGeometry fine = g;
  Vec3 shift{0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    fine.size[a] = g.size[a] * factor[a];
    fine.spacing_mm[a] = g.spacing_mm[a] / static_cast<double>(factor[a]);
    shift[a] = -0.5 * static_cast<double>(factor[a] - 1) * fine.spacing_mm[a];
  }
  fine.origin_lps_mm = g.origin_lps_mm + g.direction * shift;
  return fine;
}

}  // namespace

Index3 workingGridFactor(const VolumeGeometry& g, double finest_mm) {
  Index3 factor{1, 1, 1};
  if (finest_mm <= 0) return factor;
  for (int a = 0; a < 3; ++a)
    factor[a] = std::max<int64_t>(1, static_cast<int64_t>(std::floor(g.spacing_mm[a] / finest_mm + 1e-9)));
  return factor;
}

CtVolume upsampled(const CtVolume& ct, const Index3& factor) {
  const VolumeGeometry& g = ct.geometry;
  CtVolume fine(finerGeometry(g, factor), 0);
  const VolumeGeometry& f = fine.geometry;
  // Catmull-Rom weights of the four coarse samples around each fine index along
  // each axis: fine index n lies at coarse coordinate (n + 0.5) / factor − 0.5.
  // Unlike trilinear interpolation it keeps the crest of a bone one voxel thick
  // (a 3 mm rib) above the threshold between voxel centres.
  struct Taps {
    int64_t at[4];
    double w[4];
  };
  auto tapsOf = [&](int a) {
    std::vector<Taps> taps(static_cast<size_t>(f.size[a]));
    for (int64_t n = 0; n < f.size[a]; ++n) {
      const double c = (static_cast<double>(n) + 0.5) / static_cast<double>(factor[a]) - 0.5;
      const int64_t base = static_cast<int64_t>(std::floor(c));
      const double t = c - static_cast<double>(base);
      const double w[4] = {0.5 * (-t * t * t + 2 * t * t - t), 0.5 * (3 * t * t * t - 5 * t * t + 2),
                           0.5 * (-3 * t * t * t + 4 * t * t + t), 0.5 * (t * t * t - t * t)};
      Taps& tp = taps[static_cast<size_t>(n)];
      for (int k = 0; k < 4; ++k) {
        tp.at[k] = std::clamp<int64_t>(base - 1 + k, 0, g.size[a] - 1);
        tp.w[k] = w[k];
      }
    }
    return taps;
  };
  const std::vector<Taps> tx = tapsOf(0), ty = tapsOf(1), tz = tapsOf(2);
  parallelFor(0, f.size[2], [&](int64_t z) {
    const Taps& cz = tz[static_cast<size_t>(z)];
    for (int64_t y = 0; y < f.size[1]; ++y) {
      const Taps& cy = ty[static_cast<size_t>(y)];
      for (int64_t x = 0; x < f.size[0]; ++x) {
        const Taps& cx = tx[static_cast<size_t>(x)];
        double v = 0;
        for (int k = 0; k < 4; ++k)
          for (int j = 0; j < 4; ++j) {
            const double wzy = cz.w[k] * cy.w[j];
            if (wzy == 0) continue;
            for (int i = 0; i < 4; ++i) v += wzy * cx.w[i] * ct.at(cx.at[i], cy.at[j], cz.at[k]);
          }
        fine.at(x, y, z) = static_cast<int16_t>(std::clamp<long>(std::lround(v), -32768, 32767));
      }
    }
  });
  return fine;
}

Volume<uint8_t> upsampledNearest(const Volume<uint8_t>& mask, const Index3& factor) {
  Volume<uint8_t> fine(finerGeometry(mask.geometry, factor), 0);
  const VolumeGeometry& f = fine.geometry;
  for (int64_t z = 0; z < f.size[2]; ++z)
    for (int64_t y = 0; y < f.size[1]; ++y)
      for (int64_t x = 0; x < f.size[0]; ++x) fine.at(x, y, z) = mask.at(x / factor[0], y / factor[1], z / factor[2]);
  return fine;
}

Volume<uint32_t> coarseIdsOf(const Volume<uint32_t>& fine, const Index3& factor, const Volume<uint8_t>& inside) {
  const VolumeGeometry& coarse = inside.geometry;
  Volume<uint32_t> out(coarse, 0);
  parallelFor(0, coarse.size[2], [&](int64_t z) {
    std::vector<uint32_t> block;
    for (int64_t y = 0; y < coarse.size[1]; ++y)
      for (int64_t x = 0; x < coarse.size[0]; ++x) {
        if (!inside.at(x, y, z)) continue;
        block.clear();
        for (int64_t dz = 0; dz < factor[2]; ++dz)
          for (int64_t dy = 0; dy < factor[1]; ++dy)
            for (int64_t dx = 0; dx < factor[0]; ++dx) {
              const uint32_t id = fine.at(x * factor[0] + dx, y * factor[1] + dy, z * factor[2] + dz);
              if (id != 0) block.push_back(id);
            }
        if (block.empty()) continue;
        std::sort(block.begin(), block.end());
        uint32_t best = block.front();
        size_t most = 0;
        for (size_t i = 0; i < block.size();) {
          size_t j = i;
          while (j < block.size() && block[j] == block[i]) ++j;
          if (j - i > most) most = j - i, best = block[i];
          i = j;
        }
        out.at(x, y, z) = best;
      }
  });
  // Breadth first from every voxel with an id, through voxels of `inside` without one.
  std::vector<int64_t> front;
  for (size_t v = 0; v < out.voxels.size(); ++v)
    if (out.voxels[v] != 0) front.push_back(static_cast<int64_t>(v));
  std::vector<int64_t> next;
  while (!front.empty()) {
    next.clear();
    for (int64_t v : front)
      forEachFaceNeighbour(coarse, v, [&](int64_t n, int) {
        if (!inside.voxels[static_cast<size_t>(n)] || out.voxels[static_cast<size_t>(n)] != 0) return;
        out.voxels[static_cast<size_t>(n)] = out.voxels[static_cast<size_t>(v)];
        next.push_back(n);
      });
    front.swap(next);
  }
  return out;
}

}  // namespace osteon::segmentation
