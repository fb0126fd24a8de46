// Helpers shared by the coder tests: random dictionaries and descriptors, dense code columns.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <random>

#include "recognition/coder.hpp"

namespace icub::recognition::testing {

// `size` atoms in R^dimension, unit norm (as SIFT-like data), seeded.
inline std::shared_ptr<const Dictionary> unit_dictionary(int dimension, int size, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<float> normal;
  auto d = std::make_shared<Dictionary>();
  d->atoms.resize(dimension, size);
  for (int i = 0; i < d->atoms.size(); ++i) d->atoms.data()[i] = normal(generator);
  d->atoms.colwise().normalize();
  return d;
}

inline Eigen::MatrixXf random_descriptors(int dimension, int count, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  Eigen::MatrixXf x(dimension, count);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = uniform(generator);
  x.colwise().normalize();
  return x;
}

inline Eigen::VectorXf dense_column(const Codes& codes, int column) {
  return Eigen::VectorXf(codes.col(column));
}

}  // namespace icub::recognition::testing
