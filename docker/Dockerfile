# foid as a container: foidd (with foid-worker beside it) and the client foid.
#   docker build -f docker/Dockerfile -t foid .          (from the repository root)
# The build stage compiles foid and runs its unit tests; the runtime stage holds the runtime
# libraries and the binaries only, runs as the user foid and keeps the SQLite database on the
# volume /var/lib/foid. docker/test.sh builds it with podman on a local base image
# (--build-arg BASE_IMAGE=localhost/debian:bookworm); a Docker host uses debian:bookworm.
ARG BASE_IMAGE=debian:bookworm

FROM ${BASE_IMAGE} AS build
# The installer alone first: its layer (the toolchain and -dev packages) survives source edits.
COPY .ci/install_dependencies.sh /src/.ci/install_dependencies.sh
RUN bash /src/.ci/install_dependencies.sh && apt-get clean && rm -rf /var/lib/apt/lists/*
COPY . /src
WORKDIR /src
# RelWithDebInfo with line tables only (-g1), exactly the configuration CI tests
# (tests/run_all.sh): failures in the image's CTest still name file:line, the compile takes a
# third less time than with full -g, and the debug information is stripped on install anyway.
RUN bash .ci/build.sh /build -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
      -DFOID_BUILD_TESTS=ON -DFOID_BUILD_BENCHMARKS=OFF
# Every test, the end-to-end ones too: foidd, its workers and the client over Cyclone DDS on
# the build container's loopback interface (tests/cyclonedds-loopback.xml), 2-3 minutes.
# libblas.so.3 is OpenBLAS (.ci/install_dependencies.sh installs the serial build; apt may
# bring the pthread one too, which then takes priority). One BLAS thread, as foidd gives its
# workers: with more, `foid run` in-process rounds
# differently from the workers and the DaemonJobs tests that compare the two fail. The
# memory-limit tests run too: workers apply RLIMIT_AS after OpenBLAS has its buffer
# (server/worker/memory_limit.h).
SHELL ["/bin/bash", "-o", "pipefail", "-c"]
RUN OPENBLAS_NUM_THREADS=1 ctest --test-dir /build --output-on-failure -j "$(nproc)"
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
