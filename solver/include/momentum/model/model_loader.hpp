#pragma once
// Builds the planning Model from a model config (proto/momentum/model_config.proto) and a URDF.
#include <stdexcept>
#include <string>

#include "momentum/model/model.hpp"
#include "momentum/model_config.pb.h"

namespace momentum {

// Thrown at load time (never from an algorithm) with a message naming what was wrong.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses a protobuf text file; the error names the file, line and column.
config::ModelConfig readModelConfig(const std::string& path);

// Builds the model from a parsed config and the URDF's XML text.
Model buildModel(const config::ModelConfig& config, const std::string& urdf_xml);

// Reads the config at `path` and the URDF it names (relative to the config's directory).
Model loadModel(const std::string& config_path);
// The path of the URDF that the model config at `config_path` names.
std::string modelUrdfPath(const std::string& config_path);

// Which robot model a daemon serves and a client asks for: the URDF's robot name, and a hash of the
// model config's and the URDF's bytes (FNV-1a, 64 bits, as 16 hex digits: the same files give the
// same hash on every machine and build).
struct ModelIdentity {
  std::string name;
  std::string hash;
};
ModelIdentity modelIdentity(const std::string& config_path);

// The built-in default: the CMU ballbot config shipped in config/ballbot/.
std::string defaultModelConfigPath();

}  // namespace momentum
