# foid on Docker Compose: the daemon foidd with its SQLite database on a named volume, and a
# client service (profile "client", so `up` leaves it alone) for one-off foid commands.
# From the repository root:
#   docker compose -p foid -f docker/compose.yaml up -d --build      # build the image, start foidd
#   docker compose -p foid -f docker/compose.yaml run --rm client foid submit /examples/design_alpha_1.0.json --wait
#   docker compose -p foid -f docker/compose.yaml run --rm client foid list
#   docker compose -p foid -f docker/compose.yaml down               # SIGTERM: a clean stop; the volume stays
# Both services use docker/cyclonedds.xml from the image: unicast discovery to the service
# name "foidd", no multicast.
# No top-level `name:`: Debian bookworm's docker-compose (1.29) rejects it; `-p foid` names the
# project (so the volume is foid_foid-data) under every Compose. docker/smoke_test.sh (in CI)
# checks this file with that docker-compose.

x-foid-image: &foid-image
  image: foid:latest
  build:
    context: ..
    dockerfile: docker/Dockerfile

services:
  foidd:
    <<: *foid-image
    command: ["foidd", "--db", "/var/lib/foid/foid.sqlite", "--workers", "2"]
    volumes:
      - foid-data:/var/lib/foid
    restart: unless-stopped
    # foidd kills running workers and re-queues their units at once; the grace period only
    # covers closing the database.
    stop_grace_period: 30s

  client:
    <<: *foid-image
    profiles: ["client"]
    depends_on:
      foidd:
        condition: service_healthy
    # The example specs; mount your own folder the same way.
    volumes:
      - ../examples:/examples:ro
    command: ["foid", "health"]

volumes:
  foid-data:
