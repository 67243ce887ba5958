"""The base of every exception the package raises on purpose, and the hierarchy below it.

Each project error derives from :class:`LeapadError` *and* keeps the builtin base it had before
(``ValueError``, ``RuntimeError``, ``KeyError``, ...), so callers may catch all of the package's errors at
once with ``except LeapadError`` while existing ``except ValueError`` clauses keep working. This module
imports nothing from the package: it sits below every layer.

Hierarchy (the class, its builtin base, where it lives, and when it is raised)::

    LeapadError (Exception)
    ├── AgentBuildError (RuntimeError)            evaluation.runner: the agent cannot be built, so no case can run
    ├── AgentPluginError (RuntimeError)           agents.registry: a plugin agent that cannot be loaded or built
    ├── BankFileError (RuntimeError)              memory.db: the bank file is empty, not SQLite, or damaged
    ├── BundleError (ValueError)                  api.cases: an upload that is not an acceptable case bundle
    │   └── BundleExistsError                     api.cases: a bundle of that name was uploaded before
    ├── CaseError (ValueError)                    sim.case_files: a case that cannot be run (says what to fix)
    │   └── OutsideError                          sim.case_files: a case naming a file outside its confinement
    ├── CaseRefError (ValueError)                 api.cases: a case reference outside the case roots
    ├── CaseSelectionError (ValueError)           evaluation.cases: CASES selects nothing, or two ids collide
    ├── CheckpointError (ValueError)              learning.train: a checkpoint folder that cannot be loaded
    ├── EncoderError (RuntimeError)               memory.encoders: the encoder produced no embeddings
    ├── FilterError (ValueError)                  memory.filters: a query parameter that makes no filter
    ├── ImportFormatError (ValueError)            chat_format.records: a JSONL line that is no chat-format sample
    ├── IndexFileError (RuntimeError)             memory.index: index file missing, unreadable, or stale
    ├── LLMError (RuntimeError)                   decision.analytic.llm: endpoint failed, or reply unparsable
    ├── LoginRequired                             dashboard.web: no live session (redirect or 401)
    ├── MemoryBankError (RuntimeError)            memory.bank: base of the memory bank's errors
    │   ├── EncoderMismatchError                  memory.bank: vectors made by another encoder or dimension
    │   └── SampleNotFoundError (+ KeyError)      memory.bank: no sample with that id
    ├── PageError                                 dashboard.web: a dashboard request that cannot be served
    ├── PromptBudgetError (ValueError)            learning.lm.prompt: system prompt and scene overflow context
    ├── RelabelError (ValueError)                 evaluation.relabel: no System I run to relabel
    ├── ReplayError (ValueError)                  replay: a replay that cannot be made
    ├── ReplyFormatError (ValueError)             chat_format.prompt: a reply off the output format
    ├── ResultsFileError (ValueError)             evaluation.results: a results.json not in the schema
    │   └── FramesFileError                       evaluation.results: a damaged frame log (truncated, not JSON)
    ├── ResumeMismatchError (ValueError)          evaluation.results: --resume into another run's directory
    ├── RunFilesError (ValueError)                api.runs: a run's results or frame log is damaged (409)
    ├── RunNotFoundError (KeyError)               api.runs: no run with that id
    ├── RunSetError (ValueError)                  evaluation.run_sets: no results.json, or one that mixes agents
    ├── ServiceReplyError (http.client.HTTPException)
    │                                             services.transport: error status, or a body over the limit
    ├── TrainingDied (RuntimeError)               cli.demo: a training worker process died before it answered
    ├── UnknownAgentError (ValueError)            agents.registry: the agent name is not registered
    └── WorkerError (RuntimeError)                evaluation.worker_pool: the work raised in a worker process

``tests/unit/test_errors.py`` checks that this list and the classes in the package agree.
"""

from __future__ import annotations


class LeapadError(Exception):
    """Base of every exception the package raises on purpose (see the module docstring for the tree)."""
