// Dot products between dictionary atoms and descriptors with OpenBLAS (see coding_kernels.hpp).
//
// OpenBLAS picks its kernel for the running CPU (AVX2/AVX-512 here), which a baseline-x86-64
// build of Eigen cannot. It is set to one thread once: callers (the pipeline) parallelise over
// images themselves, and OpenBLAS's pthread flavour is safe to call from several threads.
#include <cblas.h>

#include <mutex>

#include "atom_search/coding_kernels.hpp"

namespace icub::recognition::detail {

void use_single_threaded_blas() {
  static std::once_flag single_thread;
  std::call_once(single_thread, [] { openblas_set_num_threads(1); });
}

void atom_products(const Eigen::MatrixXf& atoms, const float* descriptors, int count,
                   Eigen::MatrixXf& out) {
  use_single_threaded_blas();
  const int dimension = static_cast<int>(atoms.rows());
  const int size = static_cast<int>(atoms.cols());
  out.resize(size, count);
  if (count == 0 || size == 0) return;
  cblas_sgemm(CblasColMajor, CblasTrans, CblasNoTrans, size, count, dimension, 1.0f, atoms.data(),
              dimension, descriptors, dimension, 0.0f, out.data(), size);
}

}  // namespace icub::recognition::detail
