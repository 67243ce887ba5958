# The manual: `.venv/bin/mkdocs build --strict` (offline: no web fonts, no CDN) writes it to build/site/ (ignored
# by git); `.venv/bin/mkdocs serve` previews it. tests/static/test_docs.py builds it strictly in the suite.
site_name: leapad-service
site_description: Closed-loop SUMO co-simulation for knowledge-driven (LeapAD) driving agents
docs_dir: docs
site_dir: build/site
use_directory_urls: false
strict: true

theme:
  name: material
  font: false
  features:
    - navigation.sections
    - content.code.copy

markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

exclude_docs: |
  results/data/

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - SUMO inputs and case identity: inputs.md
  - Agents and evaluation: agents.md
  - Agent plugins: plugins.md
  - Metrics and comparisons: metrics.md
  - The two processes: processes.md
  - Memory bank: memory.md
  - Reflection: reflection.md
  - Experiments: experiments.md
  - REST API and services: api.md
  - Dashboard: dashboard.md
  - Scale-out: scale-out.md
  - Configuration: configuration.md
  - Benchmarks: benchmarks.md
  - Security: security.md
  - Contributing: contributing.md
  - Results:
      - results/index.md
      - The main job (leapad demo): results/demo.md
      - The closed loop on the hazards: results/loop-hazards.md
      - The closed loop on the real networks: results/loop-realworld.md
      - New memory of an unseen real network: results/adapt-berlin.md
      - "The gate's doubt": results/gate-doubt.md
      - System I behind the gate on the real networks: results/gate-realworld.md
      - "The gate's threshold on the real networks": results/gate-sweep-realworld.md
      - "The SSM device's cost": results/ssm-overhead.md
      - "Service mode and batching": results/service-speed.md
      - The Analytic Process on every case: results/teacher.md
      - "The language-model System I: diagnosis and recipe": results/lm-recipe.md
