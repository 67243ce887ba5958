# Single-machine deployment. `docker compose run --rm leapad eval ...` runs any command; `docker compose up
# demo` runs the main job. Results land in the `runs` volume.
services:
  demo:
    build: .
    image: leapad-service:latest
    command: ["demo", "--out", "/runs/demo", "--workers", "2"]
    environment:
      LEAPAD_SEED: "42"
    volumes:
      - runs:/runs
  leapad:
    image: leapad-service:latest
    profiles: ["cli"]
    volumes:
      - runs:/runs
volumes:
  runs: {}
