"""The base of every exception the package raises on purpose, its families, and the hierarchy below them.

Each project error derives from :class:`LeapadError` through one family (:class:`AgentError`, :class:`AuthError`,
:class:`BankError`, ``CaseError``, :class:`ModelError`, :class:`RunError`, :class:`ServiceError`), *and* keeps the
builtin base it had before (``ValueError``, ``RuntimeError``, ``KeyError``, ...). So callers may catch all of the
package's errors with ``except LeapadError``, one area's with its family (``except BankError``: the bank file,
the encoder, the index, a filter), while existing ``except ValueError`` clauses keep working. A family adds no
builtin base of its own, so catching a builtin never starts catching a family's other members (``CaseError`` is
a ``ValueError``, as every member of its family is).

:class:`NotFoundError` is mixed into the errors that say "no such thing" (a sample, a run, a job): the API
answers each with 404 and its message, in one place (``leapad_service.api.errors``). Its ``str()`` is the
message even where the error is also a ``KeyError`` (whose own ``str()`` would quote it).

This module imports nothing from the package: it sits below every layer. ``CaseError`` lives with the case
files (``sim.case_files``), where it is raised most; the other families are defined here.

Hierarchy (the class, its builtin base, where it lives, and when it is raised)::

    LeapadError (Exception)
    ├── AgentError                                errors: base of the errors of finding and building agents
    │   ├── AgentBuildError (RuntimeError)        evaluation.runner: the agent cannot be built
    │   ├── AgentPluginError (RuntimeError)       agents.registry: a plugin's entry point that builds no agent
    │   └── UnknownAgentError (ValueError)        agents.registry: the agent name is not registered
    ├── AuthError                                 errors: base of the login errors
    │   └── LoginRequiredError                    dashboard.web: no live session (redirect or 401)
    ├── BankError                                 errors: base of the memory bank's errors
    │   ├── BankFileError (RuntimeError)          memory.db: the bank file is empty, not SQLite, or damaged
    │   ├── EncoderError (RuntimeError)           memory.encoders: the encoder produced no embeddings
    │   ├── EncoderMismatchError (RuntimeError)   memory.bank: vectors of another encoder or dimension
    │   ├── FilterError (ValueError)              memory.filters: a query parameter that makes no filter
    │   ├── ImportFormatError (ValueError)        chat_format.records: a JSONL line, no chat sample
    │   ├── IndexFileError (RuntimeError)         memory.index: index file missing, unreadable, or stale
    │   └── SampleNotFoundError (+ NotFoundError, RuntimeError, KeyError)
    │                                             memory.bank: no sample with that id
    ├── CaseError (ValueError)                    sim.case_files: base; a case that cannot be run
    │   ├── BundleError                           api.cases: an upload that is not an acceptable case bundle
    │   │   └── BundleExistsError                 api.cases: a bundle of that name was uploaded before
    │   ├── CaseRefError                          api.cases: a case reference outside the case roots
    │   ├── CaseSelectionError                    evaluation.cases: CASES selects nothing, ids collide
    │   ├── OutsideError                          sim.case_files: a case naming a file outside its folder
    │   └── OverlappingCasesError                 pipelines.unseen_place: a case both evaluated and driven
    ├── ModelError                                errors: base of the models' and training's errors
    │   ├── CheckpointError (ValueError)          learning.train: a checkpoint folder that cannot be loaded
    │   ├── MissingModelError (ValueError)        pipelines.experiment_setup: an experiment has no model
    │   ├── PromptBudgetError (ValueError)        learning.lm.prompt: prompt and scene overflow context
    │   ├── ReplyFormatError (ValueError)         chat_format.prompt: a reply off the output format
    │   ├── TrainingDiedError (RuntimeError)      pipelines.parallel_training: a training worker died
    │   └── TrainingSetError (ValueError)         pipelines.experiment_setup: the bank trains no model
    ├── NotFoundError                             errors: mixin of the "no such ..." errors (404)
    ├── PageError                                 dashboard.web: a dashboard request that cannot be served
    ├── RunError                                  errors: base of the errors of runs and their files
    │   ├── DiagnosisError (ValueError)           evaluation.lm_diagnosis: no heuristic-lm run to diagnose
    │   ├── RelabelError (ValueError)             evaluation.relabel: no System I run to relabel
    │   ├── ReplayError (ValueError)              cli.replay: a replay that cannot be made
    │   ├── ResultsFileError (ValueError)         evaluation.results: a results.json not in the schema
    │   │   └── FramesFileError                   evaluation.results: a damaged frame log (truncated, not JSON)
    │   ├── ResumeMismatchError (ValueError)      evaluation.results: --resume into another run's directory
    │   ├── RunFilesError (ValueError)            api.runs: a run's results or frame log is damaged (409)
    │   ├── RunNotFoundError (+ NotFoundError, KeyError)
    │   │                                         api.runs: no run with that id
    │   ├── RunSetError (ValueError)              evaluation.run_sets: no results.json, mixed agents
    │   └── WorkerError (RuntimeError)            evaluation.worker_pool: the work raised in a worker
    └── ServiceError                              errors: base of the errors of services called
        ├── BodyError                             services.fast_paths: a request a service refuses (4xx)
        ├── LLMError (RuntimeError)               decision.analytic.llm: endpoint failed, or reply unparsable
        └── ServiceReplyError (http.client.HTTPException)
                                                  services.transport: error status, or a body over the limit

``tests/unit/test_errors.py`` checks that this list and the classes in the package agree, and that a family
adds no builtin base.
"""

from __future__ import annotations


class LeapadError(Exception):
    """Base of every exception the package raises on purpose (see the module docstring for the tree)."""


class NotFoundError(LeapadError):
    """The thing asked for does not exist (a sample, a run, a job): the API answers 404 with the message.

    Mixed into the families' "no such ..." errors, or raised as it is; ``str()`` is the message, also for the
    errors that are ``KeyError`` too.
    """

    def __str__(self) -> str:
        return str(self.args[0]) if len(self.args) == 1 else super().__str__()


class AgentError(LeapadError):
    """Base of the errors of finding and building an agent: no case can be driven without one."""


class AuthError(LeapadError):
    """Base of the errors of logging in: who is asking is not known, or may not ask."""


class BankError(LeapadError):
    """Base of the memory bank's errors: its file, its encoder, its index, a filter, an import."""


class ModelError(LeapadError):
    """Base of the errors of the agents' models: checkpoints, prompts and replies, training."""


class RunError(LeapadError):
    """Base of the errors of runs (``leapad eval`` and the tools over its results) and of their files."""


class ServiceError(LeapadError):
    """Base of the errors of the services and endpoints the package calls (the LLM, the process services)."""
