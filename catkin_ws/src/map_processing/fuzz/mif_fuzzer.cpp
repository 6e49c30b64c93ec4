/// libFuzzer harness of the MIF/MID reader, the floorplan conventions and the lane builder.
/// Input: the MIF text, then optionally a 0x1e byte (ASCII record separator, never in a real
/// map) and the MID text. The documented errors (ParseError, GraphBuildError) are expected
/// answers to bad input; anything else escaping, a sanitizer report or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "map_processing/floorplan_reader.h"
#include "map_processing/lane_builder.h"
#include "map_processing/mif_reader.h"
#include "map_processing/parse_error.h"

namespace mp = map_processing;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find('\x1e');
  std::istringstream mif(input.substr(0, cut));
  std::istringstream mid(cut == std::string::npos ? std::string() : input.substr(cut + 1));
  try
  {
    const mp::MifFile file = mp::parseMif(mif, "fuzz.mif", cut == std::string::npos ? nullptr : &mid, "fuzz.mid");
    (void)mp::describeObjects(file);
    // Small limits keep every input to milliseconds: the sample maps (50 x 30 m) still build,
    // at a coarsened resolution; bigger ones are refused by the documented errors.
    mp::FloorplanLimits limits;
    limits.max_room_size_m = 200.0;
    const mp::Floorplan plan = mp::floorplanFromMif(file, limits);
    mp::GraphParams params;
    params.max_grid_cells = 40000;
    (void)mp::buildLaneGraph(plan, params);
  }
  catch (const mp::ParseError&)
  {
  }
  catch (const mp::GraphBuildError&)
  {
  }
  return 0;
}
