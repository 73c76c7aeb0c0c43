# foid as a container: foidd (with foid-worker beside it) and the client foid.
#   docker build -f docker/Dockerfile -t foid .          (from the repository root)
# The build stage compiles foidd, foid-worker and foid in Release, without the test suite: CI
# runs every test (tests/run_all.sh), the image does not. The runtime stage holds the runtime
# libraries and the binaries only, runs as the user foid and keeps the SQLite database on the
# volume /var/lib/foid. docker/test.sh builds it with podman on a local base image
# (--build-arg BASE_IMAGE=localhost/debian:bookworm) and checks it end to end; a Docker host
# uses debian:bookworm.
ARG BASE_IMAGE=debian:bookworm

FROM ${BASE_IMAGE} AS build
# The installer alone first: its layer (the toolchain and -dev packages) survives source edits.
# Only the build dependencies: no GoogleTest, lld, clang, gnuplot, Chromium or SciPy.
COPY .ci/install_dependencies.sh /src/.ci/install_dependencies.sh
RUN FOID_INSTALL_TEST_TOOLS=0 bash /src/.ci/install_dependencies.sh \
 && apt-get clean && rm -rf /var/lib/apt/lists/*
COPY . /src
WORKDIR /src
SHELL ["/bin/bash", "-o", "pipefail", "-c"]
# The three programs the image installs and the libraries they link, nothing else, as a unity
# build: each library's sources compiled in a few batches, so that Eigen's and nlohmann/json's
# headers are parsed and instantiated once a batch instead of once a file (parsing is 55-85 %
# of a file's -O2 compile here); the compile was most of the image's build time (docs/service.md
# "Docker").
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON \
      -DFOID_BUILD_TESTS=OFF -DFOID_BUILD_BENCHMARKS=OFF >/dev/null \
 && cmake --build /build -j "$(nproc)" --target foidd foid-worker foid
# The runtime packages are those that own the libraries the binaries load, and libmatio, which
# foid opens only when it writes a MAT file (client/export/matio_library.h).
RUN cmake --install /build --prefix /opt/foid --strip \
 && ! ldd /opt/foid/bin/* | grep 'not found' \
 && matio=$(ldconfig -p | awk '$1 ~ /^libmatio\.so\.[0-9]+$/ { print $NF; exit }') \
 && test -n "$matio" \
 && { ldd /opt/foid/bin/* | awk '$2 == "=>" && $3 ~ /^\// { print $3 }'; echo "$matio"; } | sort -u \
  | while read -r library; do \
      real=$(readlink -f "$library") && dpkg -S "*${real#/usr}" || exit 1; \
    done \
  | sed 's/: \/.*//' | tr ',' '\n' | sed 's/:.*//; s/^ *//' | sort -u >/opt/foid/runtime-packages \
 && tr '\n' ' ' </opt/foid/runtime-packages

FROM ${BASE_IMAGE}
COPY --from=build /opt/foid/runtime-packages /tmp/foid-runtime-packages
RUN apt-get update -qq \
 && xargs -a /tmp/foid-runtime-packages env DEBIAN_FRONTEND=noninteractive \
      apt-get install -y -qq --no-install-recommends >/dev/null \
 && apt-get clean && rm -rf /var/lib/apt/lists/* /tmp/foid-runtime-packages
RUN useradd --uid 10001 --user-group --no-create-home --home-dir /var/lib/foid \
      --shell /usr/sbin/nologin foid \
 && install -d -o foid -g foid -m 0750 /var/lib/foid
# foid-worker stays beside foidd: foidd starts the workers from its own directory.
COPY --from=build /opt/foid/bin/foidd /opt/foid/bin/foid-worker /opt/foid/bin/foid /usr/local/bin/
COPY docker/cyclonedds.xml /etc/foid/cyclonedds.xml
# One BLAS thread also for `foid run` here, so that it gives foidd's numbers to the last bit.
ENV CYCLONEDDS_URI=file:///etc/foid/cyclonedds.xml OPENBLAS_NUM_THREADS=1
USER foid
WORKDIR /var/lib/foid
VOLUME /var/lib/foid
# foidd stops cleanly on SIGTERM: running units are re-queued and the database closed (exit 0).
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=10s --timeout=20s --start-period=20s --retries=3 \
  CMD foid health --timeout 10 >/dev/null || exit 1
CMD ["foidd", "--db", "/var/lib/foid/foid.sqlite"]
