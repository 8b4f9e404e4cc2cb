// vtkBenchmarkUtilities.h: what the benchmark and report programs share:
// medians, timed renders, offscreen windows, comma-separated arguments.
#ifndef vtkBenchmarkUtilities_h
#define vtkBenchmarkUtilities_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace vtkBenchmark
{
inline double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

/// The quartiles of a sample (linear between order statistics): the
/// median and the interquartile range around it.
struct Spread
{
  double Q1 = 0.0;
  double Median = 0.0;
  double Q3 = 0.0;
};
inline Spread Quartiles(std::vector<double> values)
{
  Spread spread;
  if (values.empty())
  {
    return spread;
  }
  std::sort(values.begin(), values.end());
  auto at = [&](double q)
  {
    const double position = q * (values.size() - 1);
    const size_t below = static_cast<size_t>(position);
    const size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - below) * (values[above] - values[below]);
  };
  spread.Q1 = at(0.25);
  spread.Median = at(0.5);
  spread.Q3 = at(0.75);
  return spread;
}

/// 0 .. n-1 in an order of its own for each round (the configurations of a
/// study take turns in a new order every round, so that drift in the
/// machine does not favour the one that always runs first).
inline std::vector<size_t> ShuffledOrder(size_t n, unsigned round)
{
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i)
  {
    order[i] = i;
  }
  std::mt19937 generator(1234u + 7919u * round);
  std::shuffle(order.begin(), order.end(), generator);
  return order;
}

/// The window's picture (RGB, rows from the bottom).
inline std::vector<unsigned char> Capture(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
}

/// Milliseconds of one Render(), until the GPU is done with it.
inline double TimedRender(vtkRenderWindow* window)
{
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  window->WaitForCompletion();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

/// An offscreen window of the given size, without multisampling.
inline vtkSmartPointer<vtkRenderWindow> NewOffscreenWindow(int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  return window;
}

/// --size W H, --frames N, --rounds R: consumes argv[i] (and its values,
/// advancing i) and returns true if it is one of them.
inline bool ParseTimingArgument(
  int argc, char* argv[], int& i, int& width, int& height, int& frames, int& rounds)
{
  const std::string arg = argv[i];
  if (arg == "--size" && i + 2 < argc)
  {
    width = std::max(1, std::atoi(argv[++i]));
    height = std::max(1, std::atoi(argv[++i]));
    return true;
  }
  if ((arg == "--frames" || arg == "--rounds") && i + 1 < argc)
  {
    (arg == "--frames" ? frames : rounds) = std::max(1, std::atoi(argv[++i]));
    return true;
  }
  return false;
}

/// Write an RGB picture (floats in [0, 1], rows from the bottom) as a PNG file.
inline void WritePicture(const std::string& path, const std::vector<float>& rgb, int w, int h)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (size_t k = 0; k < rgb.size(); ++k)
  {
    colors->SetValue(static_cast<vtkIdType>(k),
      static_cast<unsigned char>(std::min(255.f, std::max(0.f, rgb[k] * 255.f + 0.5f))));
  }
  image->GetPointData()->SetScalars(colors);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
}

/// Render a window (a chart view's, say) and write it as a PNG file.
inline void WritePNG(vtkRenderWindow* window, const std::string& path)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
}

/// Run `command` (a child process of the benchmark) and hand its standard
/// output to `read`. Returns whether it ran and exited with 0.
inline bool RunProcess(const std::string& command, const std::function<void(FILE*)>& read)
{
  FILE* child = popen(command.c_str(), "r");
  if (!child)
  {
    return false;
  }
  read(child);
  return pclose(child) == 0;
}

/// Makes the output directory `dir` (and its parents) if it is not there;
/// says so on stderr when it cannot.
inline bool MakeOutputDirectory(const std::string& dir)
{
  if (!vtksys::SystemTools::MakeDirectory(dir))
  {
    std::fprintf(stderr, "cannot make the output directory %s\n", dir.c_str());
    return false;
  }
  return true;
}

/// The command line of a benchmark that takes only --size W H, --frames N,
/// --rounds R and --out DIR, the last made if it is not there. False (after
/// the usage on stderr, or why the folder could not be made) when the
/// benchmark should stop.
inline bool ParseTimingArguments(int argc, char* argv[], int& width, int& height, int& frames,
  int& rounds, std::string& out)
{
  for (int i = 1; i < argc; ++i)
  {
    if (ParseTimingArgument(argc, argv, i, width, height, frames, rounds))
    {
      continue;
    }
    if (std::string(argv[i]) == "--out" && i + 1 < argc)
    {
      out = argv[++i];
      continue;
    }
    std::fprintf(stderr, "usage: %s [--size W H] [--frames N] [--rounds R] [--out DIR]\n", argv[0]);
    return false;
  }
  return MakeOutputDirectory(out);
}

/// "a,b,c" as {"a", "b", "c"}.
inline std::vector<std::string> SplitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    items.push_back(item);
  }
  return items;
}
}

#endif
