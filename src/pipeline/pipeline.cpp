#include "lion/pipeline/pipeline.h"

#include <stdexcept>

namespace lion {

const char* toString(PipelineMethod m) {
  switch (m) {
    case PipelineMethod::kLion: return "lion";
    case PipelineMethod::kScanToScan: return "scan-to-scan";
    case PipelineMethod::kWio: return "wio";
    case PipelineMethod::kHero: return "hero";
  }
  return "?";
}

const std::vector<std::string>& pipelineMethodNames() {
  static const std::vector<std::string> names = {
      toString(PipelineMethod::kLion), toString(PipelineMethod::kScanToScan), toString(PipelineMethod::kWio),
      toString(PipelineMethod::kHero)};
  return names;
}

PipelineMethod parsePipelineMethod(const std::string& name) {
  const auto& names = pipelineMethodNames();
  std::string known;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (name == names[i]) return static_cast<PipelineMethod>(i);
    known += (i > 0 ? " | " : "") + names[i];
  }
  throw std::invalid_argument("unknown method '" + name + "' (" + known + ")");
}

bool emitsKeyframes(PipelineMethod m) { return m != PipelineMethod::kWio; }
bool emitsSwitches(PipelineMethod m) { return m == PipelineMethod::kHero; }

}  // namespace lion
