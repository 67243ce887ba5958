# One image for every leapad-service process: the CLI, the HTTP services, the reflection worker and Ray nodes.
# `pip install .` builds and installs the wheel, which carries the alembic migrations and the bundled SUMO
# scenarios inside the package (setup.py), so nothing is read from /app at run time.
FROM python:3.11-slim
WORKDIR /app
COPY pyproject.toml setup.py README.md ./
COPY lock ./lock
COPY leapad_service ./leapad_service
COPY sumo_scenarios ./sumo_scenarios
COPY migrations ./migrations
COPY benchmarks ./benchmarks
# the lock pins torch's CPU build (2.13.0+cpu): pass --build-arg PIP_EXTRA_INDEX_URL=<PyTorch's CPU wheel index>
ARG PIP_EXTRA_INDEX_URL=""
# the committed lock (exact versions and hashes), then the package alone
RUN pip install --no-cache-dir -r lock/scale.txt && pip install --no-cache-dir --no-deps --no-build-isolation . \
    && rm -rf /app/build
WORKDIR /data
ENTRYPOINT ["leapad"]
CMD ["--help"]
