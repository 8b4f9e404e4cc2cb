/**
 * @file   vtkGBufferChannels.h
 * @brief  The G-buffer's channels, as the module's classes name them.
 *
 * vtkGBufferPass::Channel takes these values; the helpers that only need
 * the channels (targets, report) include this header, not the pass.
 */
#ifndef vtkGBufferChannels_h
#define vtkGBufferChannels_h

#include <string> // for GetNames()

namespace vtkGBufferChannels
{
enum Channel
{
  ALBEDO = 0,
  NORMAL = 1,
  DEPTH = 2,
  MATERIAL = 3,
  VELOCITY = 4,
  NUMBER_OF_CHANNELS = 5
};

/// "Albedo", "Normal", "Depth", "Material", "Velocity"; "Unknown" otherwise.
inline const char* GetName(int channel)
{
  static const char* const names[NUMBER_OF_CHANNELS] = { "Albedo", "Normal", "Depth", "Material",
    "Velocity" };
  return (channel >= 0 && channel < NUMBER_OF_CHANNELS) ? names[channel] : "Unknown";
}

/// Bit of a channel in a channel mask (0 for an unknown channel).
inline int GetBit(int channel)
{
  return (channel >= 0 && channel < NUMBER_OF_CHANNELS) ? 1 << channel : 0;
}

/// The names of a mask's channels, each after a space (" Albedo Depth").
inline std::string GetNames(int mask)
{
  std::string names;
  for (int channel = 0; channel < NUMBER_OF_CHANNELS; ++channel)
  {
    names += (mask & GetBit(channel)) ? std::string(" ") + GetName(channel) : std::string();
  }
  return names;
}
}

#endif
// VTK-HeaderTest-Exclude: vtkGBufferChannels.h
