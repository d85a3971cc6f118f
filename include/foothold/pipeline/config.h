// The pipeline's YAML config (docs/pipeline.md; config/default.yaml holds every key with its
// default): every PipelineOptions field under a key named with its unit (radius_m,
// max_slope_deg, ...), the fit's options under "fit:", the score's under "score:", and the foot.
// Keys left out keep their defaults; unknown keys and values of the wrong type are errors that
// name the file, the line and the key, and values that break an option's rule errors that name
// the file, the option, its value and the rule.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "foothold/pipeline/pipeline_options.h"

namespace foothold {

/// A parsed config.
struct PipelineConfig {
  /// "foot": the foot's text form (foot_factory.h), when the file names one.
  std::optional<std::string> foot;
  /// The options: the defaults, overridden by the file's keys.
  PipelineOptions options;
};

/// Parses config text; `source` (a file name) starts every error message. Values are applied on
/// top of `base` (default: PipelineOptions{}).
/// @throws foothold::ParseError naming source, line and key for YAML syntax errors, a document
///     that is not a mapping, unknown keys, wrong types or a foot that ParseFoot rejects, and
///     naming source and PipelineOptions::Validate's message for options that fail it.
PipelineConfig ParsePipelineConfig(std::string_view text, std::string_view source,
                                   const PipelineOptions& base = {});

/// Reads and parses a config file. @throws foothold::ParseError as ParsePipelineConfig, or if
///     the file cannot be read.
PipelineConfig ReadPipelineConfig(const std::filesystem::path& path,
                                  const PipelineOptions& base = {});

}  // namespace foothold
