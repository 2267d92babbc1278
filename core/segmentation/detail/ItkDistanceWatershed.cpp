#include "detail/ItkDistanceWatershed.h"

#include <algorithm>

#include <itkConnectedComponentImageFilter.h>
#include <itkImage.h>
#include <itkMorphologicalWatershedFromMarkersImageFilter.h>
#include <itkRegionalMaximaImageFilter.h>

namespace osteon::segmentation::detail {
namespace {

using FloatImage = itk::Image<float, 3>;
using MaskImage = itk::Image<uint8_t, 3>;
using LabelImage = itk::Image<uint32_t, 3>;

template <class Image, class T>
typename Image::Pointer imageOf(const std::vector<T>& values, const int64_t* size) {
  auto image = Image::New();
  typename Image::SizeType itk_size;
  for (unsigned d = 0; d < 3; ++d) itk_size[d] = static_cast<itk::SizeValueType>(size[d]);
  image->SetRegions(typename Image::RegionType(itk_size));
  image->Allocate();
  std::copy(values.begin(), values.end(), image->GetBufferPointer());
  return image;
}

}  // namespace

std::vector<uint32_t> runItkDistanceWatershed(const std::vector<float>& depth, const std::vector<uint8_t>& inside,
                                              const int64_t* size) {
  // Hills become valleys for ITK's flooding; outside is the highest ground, flooded last.
  float deepest = 0;
  for (float d : depth) deepest = std::max(deepest, d);
  std::vector<float> landscape(depth.size());
  for (size_t v = 0; v < depth.size(); ++v) landscape[v] = inside[v] ? deepest - depth[v] : deepest + 1;
  FloatImage::Pointer height = imageOf<FloatImage>(landscape, size);
  FloatImage::Pointer hills = imageOf<FloatImage>(depth, size);

  auto maxima = itk::RegionalMaximaImageFilter<FloatImage, MaskImage>::New();
  maxima->SetInput(hills);
  maxima->SetFullyConnected(true);
  maxima->SetFlatIsMaxima(false);
  maxima->SetForegroundValue(1);
  maxima->SetBackgroundValue(0);
  maxima->Update();
  MaskImage::Pointer peaks = maxima->GetOutput();
  uint8_t* peak = peaks->GetBufferPointer();
  for (size_t v = 0; v < inside.size(); ++v)
    if (!inside[v]) peak[v] = 0;

  auto components = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
  components->SetInput(peaks);
  components->SetFullyConnected(true);
  components->Update();

  auto watershed = itk::MorphologicalWatershedFromMarkersImageFilter<FloatImage, LabelImage>::New();
  watershed->SetInput(height);
  watershed->SetMarkerImage(components->GetOutput());
  watershed->SetMarkWatershedLine(false);
  watershed->SetFullyConnected(true);
  watershed->Update();
  const uint32_t* basin = watershed->GetOutput()->GetBufferPointer();
  std::vector<uint32_t> out(inside.size(), 0);
  for (size_t v = 0; v < inside.size(); ++v)
    if (inside[v]) out[v] = basin[v];
  return out;
}

}  // namespace osteon::segmentation::detail
