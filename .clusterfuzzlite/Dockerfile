# ClusterFuzzLite build image (the documented layout: .clusterfuzzlite/{Dockerfile,build.sh,project.yaml}).
# Not built on the project's machines (no container runtime there); build.sh is run as it is
# by the project instead (fuzz/README.md). nhmd needs CMake >= 3.25 and Debian 12's packages,
# listed in scripts/install-deps.sh: the script installs them (and a newer CMake comes from pip).
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && apt-get install -y --no-install-recommends ninja-build pkg-config \
      libgmp-dev libfmt-dev zlib1g-dev libopenmesh-dev libcli11-dev nlohmann-json3-dev \
      libexodusii-dev libnetcdf-dev libcgns-dev && \
    pip3 install "cmake>=3.25"
COPY . $SRC/nhmd
WORKDIR $SRC/nhmd
COPY .clusterfuzzlite/build.sh $SRC/
