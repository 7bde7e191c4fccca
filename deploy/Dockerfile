# Momentum's image: momentumd, momentum-controller (with its simulated robot) and the momentum CLI.
# Build stage: the -dev packages and the compilers; runtime stage: only the shared libraries the
# binaries load (found by ldd in the build stage), the binaries and config/.
# Build without a registry: deploy/build-image.sh (a debootstrapped base, podman --isolation=chroot).
ARG BASE=debian:bookworm-slim

FROM ${BASE} AS build
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends \
      build-essential cmake ninja-build pkg-config ca-certificates \
      libeigen3-dev coinor-libipopt-dev liblapack-dev libblas-dev liburdfdom-dev libprotobuf-dev protobuf-compiler \
      libspdlog-dev libfmt-dev libdart-dev libdart-utils-urdf-dev libopenblas0-pthread \
      libfastrtps-dev libfastcdr-dev fastddsgen nodejs npm libgtest-dev \
    && rm -rf /var/lib/apt/lists/*
# npm behind a TLS-intercepting proxy: build-image.sh mounts the host's CA bundle here.
ENV NODE_EXTRA_CA_CERTS=/run/host-ca.crt
# The binaries look for their default configs where the sources were: /opt/momentum/config.
COPY . /opt/momentum
RUN cmake -S /opt/momentum -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DMOMENTUM_BUILD_TESTS=OFF \
      -DMOMENTUM_BUILD_BENCHMARKS=OFF \
    && cmake --build /build --target momentumd momentum momentum-controller \
    && mkdir -p /out/bin \
    && cp /build/server/momentumd /build/client/momentum /build/controller/momentum-controller /out/bin/ \
    && cp /build/report/viewer.js /out/ \
    && ldd /out/bin/* | awk '/=> \//{print $3}' | sort -u | xargs -r realpath | xargs -r dpkg -S 2>/dev/null \
       | cut -d: -f1 | sort -u > /out/runtime-packages

FROM ${BASE}
ENV DEBIAN_FRONTEND=noninteractive
COPY --from=build /out/runtime-packages /tmp/runtime-packages
# fastdds-tools: `fastdds discovery`, the Discovery Server of a fleet (deploy/kubernetes/).
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends $(cat /tmp/runtime-packages) fastdds-tools \
    && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages \
    && useradd --system --create-home --home-dir /var/lib/momentum momentum
COPY --from=build /out/bin/ /usr/local/bin/
COPY --from=build /out/viewer.js /build/report/viewer.js
COPY config /opt/momentum/config
COPY report/src/template.html /opt/momentum/report/src/template.html
USER momentum
WORKDIR /var/lib/momentum
ENV MOMENTUM_DOMAIN=0
# Healthy while the daemon answers a status request on its domain.
HEALTHCHECK --interval=10s --timeout=8s --start-period=5s --retries=3 \
  CMD momentum status --domain "${MOMENTUM_DOMAIN}" --timeout 5 | grep -q " workers "
ENTRYPOINT ["/bin/sh", "-c", "exec momentumd --config /opt/momentum/config/momentumd.pbtxt --domain \"${MOMENTUM_DOMAIN}\" \"$@\"", "--"]
