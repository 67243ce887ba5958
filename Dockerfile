# One image for every leapad-service process (CLI runs now; the HTTP services join it in later versions).
FROM python:3.11-slim
WORKDIR /app
COPY pyproject.toml README.md ./
COPY leapad_service ./leapad_service
COPY sumo_scenarios ./sumo_scenarios
COPY benchmarks ./benchmarks
COPY migrations ./migrations
# torch is pinned in pyproject.toml; pass --build-arg PIP_EXTRA_INDEX_URL=<a CPU wheel index> to skip its
# multi-GB CUDA build
ARG PIP_EXTRA_INDEX_URL=""
RUN pip install --no-cache-dir ".[scale]"
ENTRYPOINT ["leapad"]
CMD ["--help"]
