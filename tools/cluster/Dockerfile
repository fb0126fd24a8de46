# The image the Kubernetes job file runs: Debian 12 with icub-twin built and installed.
#   docker build -f tools/cluster/Dockerfile -t icub-twin:0.1.0 .
FROM debian:12
COPY . /src/icub-twin
RUN /src/icub-twin/tools/setup.sh \
 && cmake -S /src/icub-twin -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
          -DICUB_TWIN_BUILD_TESTS=OFF -DICUB_TWIN_BUILD_BENCHMARKS=OFF \
 && cmake --build /build --parallel \
 && cmake --install /build \
 && rm -rf /build
