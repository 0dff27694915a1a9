// The Markdown table of an RD sweep: one row per method, one column per
// target ratio, like the paper's Table 4.
#pragma once

#include <string>
#include <vector>

#include "encoder/rd/rd_sweep.h"

namespace wtex::encoder {

std::string rd_markdown_table(const RdSweep& sweep, const std::vector<double>& ratios);

}  // namespace wtex::encoder
