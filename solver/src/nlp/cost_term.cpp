#include "momentum/nlp/cost_term.hpp"

namespace momentum {

CostData CostTerm::createData() const {
  CostData data{VectorX::Zero(weight_.size()), MatrixX::Zero(weight_.size(), static_cast<int>(variables_.size()))};
  if (diagonal()) data.jacobian.setIdentity();
  return data;
}

std::vector<int> variableRange(int begin, int count) {
  std::vector<int> out;
  for (int i = 0; i < count; ++i) out.push_back(begin + i);
  return out;
}

}  // namespace momentum
