"""scripts/drift.py's comparison of the lock with what the newest allowed versions install."""

import importlib.util

from repo_paths import ROOT

spec = importlib.util.spec_from_file_location("drift", ROOT / "scripts/drift.py")
drift = importlib.util.module_from_spec(spec)
spec.loader.exec_module(drift)


def test_pins_read_a_hashed_lock_and_a_freeze_alike():
    lock = ("tokenizers==0.23.3 \\\n    --hash=sha256:ab\n    # via wordllama\ntorch==2.13.0+cpu \\\n"
            "Typing_Extensions==4.15.0 ; python_version < '3.12'\n")
    assert drift.pins(lock) == {"tokenizers": "0.23.3", "torch": "2.13.0+cpu", "typing-extensions": "4.15.0"}
    assert drift.pins("-e file:///repo\ntokenizers==1.0.0\n") == {"tokenizers": "1.0.0"}


def test_drift_lists_moved_added_and_dropped_packages_only():
    locked = {"tokenizers": "0.23.3", "torch": "2.13.0+cpu", "gone": "1.0"}
    newest = {"tokenizers": "1.0.0", "torch": "2.13.0+cpu", "new": "2.0"}
    assert drift.drift(locked, newest) == [("gone", "1.0", "-"), ("new", "-", "2.0"),
                                           ("tokenizers", "0.23.3", "1.0.0")]


def test_the_committed_locks_agree_with_each_other():
    test_lock = drift.pins((ROOT / "lock/test.txt").read_text())
    for name in ("run.txt", "scale.txt"):
        lock = drift.pins((ROOT / "lock" / name).read_text())
        assert {k: v for k, v in lock.items() if test_lock.get(k) != v} == {}, name
    assert test_lock["tokenizers"].split(".")[0] == "0"  # wordllama breaks on tokenizers 1.0


def test_the_lock_satisfies_every_range_in_pyproject():
    """A range changed in pyproject.toml without re-locking (scripts/lock.sh) fails here."""
    import tomllib

    from packaging.requirements import Requirement

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    locks = {"run.txt": project["dependencies"],
             "test.txt": [r for extra in project["optional-dependencies"].values() for r in extra]}
    for lock_name, requirements in locks.items():
        locked = drift.pins((ROOT / "lock" / lock_name).read_text())
        for text in requirements:
            req = Requirement(text)
            version = locked.get(drift.canonical(req.name))
            assert version is not None, f"{req.name} is not in lock/{lock_name}"
            assert req.specifier.contains(version, prereleases=True), f"lock/{lock_name}: {req.name}=={version} " \
                                                                      f"is outside {req.specifier}"
