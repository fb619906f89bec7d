# The study image: `pgame` built for studies only (features studies and figures, no ROS 2 /
# DDS edge), with the parameter files and the DQN weights the studies read, and
# deploy/run-shard.sh as `pgame-shard` for a cluster's job engine (deploy/k8s,
# deploy/slurm). Build from the repository root:
#
#   docker build -f deploy/Dockerfile --build-arg PGAME_COMMIT=$(git rev-parse HEAD) -t pgame-study .
#
# PGAME_COMMIT is what the studies' manifest.json records as the commit (the build context
# has no .git) and what `pgame study merge` compares across shards.
FROM rust:1.89-slim-bookworm AS build
WORKDIR /src
COPY . .
ARG PGAME_COMMIT=unknown
ENV PGAME_COMMIT=${PGAME_COMMIT}
# RustDDS and ros2-client with pgame's patches (the lock file names the patched crates even
# for this build without ROS), downloaded from crates.io: the image has neither patch nor curl.
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends patch curl \
    && rm -rf /var/lib/apt/lists/* && bash scripts/patch-crates.sh
RUN cargo build --release --locked --no-default-features --features studies,figures --bin pgame

FROM debian:bookworm-slim
WORKDIR /opt/pgame
COPY --from=build /src/target/release/pgame /usr/local/bin/pgame
COPY deploy/run-shard.sh /usr/local/bin/pgame-shard
COPY params/ params/
COPY assets/ assets/
CMD ["pgame", "study", "--help"]
