"""One record per trained language-model System I: what its training cost and how it validated, read from the
``leapad_lm.json`` that ``leapad train-lm`` wrote into each model folder.

    python scripts/lm_trainings.py MODEL_DIR... [--json out.json]

Prints (or writes) a JSON list of flat records: the folder's name, the scratch model's size and tokenizer
(where ``lm-init`` built it), the training's steps (and whether its time limit stopped it), wall and CPU
seconds, last loss, and the validation accuracy and parse failures at 0 and k shots.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from leapad_service.learning.lm.runtime import META_FILE
from leapad_service.learning.lm.scratch import SCRATCH_FILE


def record(model: Path) -> dict[str, Any]:
    """The training record of one model folder."""
    meta = json.loads((model / META_FILE).read_text())
    t, cfg = meta["training"], meta["config"]
    out: dict[str, Any] = {"model": model.name, "seed": cfg["seed"]}
    scratch = Path(meta["base"]) / SCRATCH_FILE
    if scratch.is_file():
        base = json.loads(scratch.read_text())
        out |= {"layers": base["config"]["layers"], "hidden": base["config"]["hidden"],
                "digits": base["config"].get("digits", "merged"), "vocabulary": base["vocabulary"],
                "positions": base["config"]["context"]}
    out |= {"parameters": t["parameters"], "train_context": meta["context"], "samples": t["examples_per_epoch"],
            "epochs": cfg["epochs"], "steps": f"{t['steps']}/{t['planned_steps']}",
            "time_limit_hit": t["stopped_at_time_limit"], "wall_s": t["seconds"], "cpu_s": t["cpu_seconds"],
            "last_loss": t["last_loss"]}
    for k, v in meta.get("validation", {}).items():
        out[f"val_acc_{k}"] = v["accuracy"]
        out[f"val_unparsable_{k}"] = v["parse_failure_rate"]
    return out


def main() -> None:
    """Print or write the records."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("models", nargs="+", type=Path)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    text = json.dumps([record(m) for m in args.models], indent=2) + "\n"
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(text)
    else:
        print(text, end="")


if __name__ == "__main__":
    main()
