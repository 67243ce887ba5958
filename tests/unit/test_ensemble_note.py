"""A `--model` folder of several checkpoints is driven as an ensemble, and the command says so."""

from leapad_service.cli.main import ensemble_note


def _checkpoint(path):
    path.mkdir(parents=True)
    (path / "checkpoint.json").write_text("{}")
    return path


def test_a_folder_of_seeds_is_announced_as_an_ensemble(tmp_path):
    for seed in (0, 1, 2):
        _checkpoint(tmp_path / "heuristic" / f"seed{seed}")
    note = ensemble_note(tmp_path / "heuristic")
    assert "holds 3 checkpoints (seed0, seed1, seed2)" in note and "ensemble" in note
    assert str(tmp_path / "heuristic" / "seed0") in note


def test_one_checkpoint_says_nothing(tmp_path):
    assert ensemble_note(_checkpoint(tmp_path / "one")) is None
    single = _checkpoint(tmp_path / "parent" / "seed0")
    assert ensemble_note(single.parent) is None
