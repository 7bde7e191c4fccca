# Momentum's image: momentumd, momentum-controller (with its simulated robot) and the momentum CLI.
# Build stage: the -dev packages and the compilers, and `cmake --install` to /opt/momentum; runtime
# stage: only the shared libraries the binaries load (found by ldd in the build stage) and that
# install tree as it is (bin/, share/momentum/): the binaries find their data beside themselves.
# Build without a registry: deploy/build-image.sh (a debootstrapped base, podman --isolation=chroot).
ARG BASE=debian:bookworm-slim

FROM ${BASE} AS build
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends \
      build-essential cmake ninja-build pkg-config ca-certificates \
      libeigen3-dev coinor-libipopt-dev liblapack-dev libblas-dev libsuitesparse-dev liburdfdom-dev libprotobuf-dev protobuf-compiler \
      libspdlog-dev libfmt-dev libdart-dev libdart-utils-urdf-dev libopenblas0-pthread \
      libfastrtps-dev libfastcdr-dev fastddsgen nodejs npm libgtest-dev libcli11-dev \
      rosidl-tools python3-rosidl python3-catkin-pkg python3-empy python3-yaml \
    && rm -rf /var/lib/apt/lists/*
# npm behind a TLS-intercepting proxy: build-image.sh mounts the host's CA bundle here.
ENV NODE_EXTRA_CA_CERTS=/run/host-ca.crt
COPY . /src/momentum
# The checkout's revision for --version (the context has no .git): build-image.sh passes it; an ARG is
# in the environment of RUN, where cmake/write_version.cmake reads it.
ARG MOMENTUM_GIT_REVISION=unknown
RUN cmake -S /src/momentum -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DMOMENTUM_BUILD_TESTS=OFF \
      -DMOMENTUM_BUILD_BENCHMARKS=OFF -DCMAKE_INSTALL_PREFIX=/opt/momentum \
    && cmake --build /build --target momentumd momentum momentum-controller \
    && cmake --install /build \
    && mkdir -p /out \
    && ldd /opt/momentum/bin/* | awk '/=> \//{print $3}' | sort -u | xargs -r realpath | xargs -r dpkg -S 2>/dev/null \
       | cut -d: -f1 | sort -u > /out/runtime-packages

FROM ${BASE}
ENV DEBIAN_FRONTEND=noninteractive
COPY --from=build /out/runtime-packages /tmp/runtime-packages
# fastdds-tools: `fastdds discovery`, the Discovery Server of a fleet (deploy/kubernetes/).
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends $(cat /tmp/runtime-packages) fastdds-tools \
    && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages \
    && useradd --system --create-home --home-dir /var/lib/momentum momentum
COPY --from=build /opt/momentum /opt/momentum
ENV PATH=/opt/momentum/bin:$PATH
USER momentum
WORKDIR /var/lib/momentum
ENV MOMENTUM_DOMAIN=0
# Healthy while the daemon answers a status request on its domain.
HEALTHCHECK --interval=10s --timeout=8s --start-period=5s --retries=3 \
  CMD momentum status --domain "${MOMENTUM_DOMAIN}" --timeout 5 | grep -q " workers "
# The default config is the installed one: /opt/momentum/share/momentum/config/momentumd.pbtxt.
ENTRYPOINT ["/bin/sh", "-c", "exec momentumd --domain \"${MOMENTUM_DOMAIN}\" \"$@\"", "--"]
