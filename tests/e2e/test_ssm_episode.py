"""SUMO's SSM device on the ego, end to end on a built near miss: a car that ignores right of way crosses the
ego's priority road just before it. The episode's figures equal what SUMO's own output file says, the device
changes nothing of the drive, and an ego the loop adds itself is equipped too.

The episodes run in worker processes as `leapad eval` runs them: SUMO 1.28 keeps the first ego id a process
equips (its first --device.ssm.explicit), so a fresh worker measures whichever ego it drives first, while this
test process may have driven another ego already."""

import xml.etree.ElementTree as ET

import constructed  # the test helper module next to conftest.py
import pytest

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.sim.case import load_case, load_case_for
from leapad_service.sim.episode import run_episode
from leapad_service.sim.launch import ssm_measures
from leapad_service.sim.ssm import ssm_file

pytestmark = pytest.mark.sumo

#: it leaves N at 10 m/s when the ego (SUMO's driver, from A) is about 10 s from junction B: they meet there
CROSSER = ('<vType id="reckless" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="100" impatience="1" maxSpeed="10"/>'
           '<vehicle id="crosser" type="reckless" depart="15" departSpeed="10"><route edges="NB BS"/></vehicle>')
PROBE = {"ego_id": "probe", "ego_route": ["AB", "BC"], "ego_depart": 0.0}


def near_miss(workdir):
    """The cross-shaped network with the ego on the major road and the reckless crosser on the minor one."""
    constructed.netconvert(workdir, "priority", main_priority=3)
    return constructed.write_case(workdir, others=CROSSER)


def _evaluate(cfg, out, agent="sumo", **settings):
    store, _ = evaluate([str(cfg)], agent, out, Settings(**settings), progress=False)
    return store.ordered()[0]


def _in_process(cfg, settings, agent="sumo"):
    return run_episode(load_case_for(str(cfg), settings), make_agent(agent, settings), settings, seed=1).result


def _extremes(path, ego="ego"):
    """What SUMO's file says, read with ElementTree (not the loop's reader): per conflict of the ego its
    minTTC, maxDRAC and PET values, NA as None."""
    def value(conflict, tag):
        child = conflict.find(tag)
        return None if child is None or child.get("value") == "NA" else float(child.get("value"))

    return [(value(c, "minTTC"), value(c, "maxDRAC"), value(c, "PET"))
            for c in ET.parse(path).getroot().iter("conflict") if c.get("ego") == ego]


def test_the_episode_figures_are_sumos_own_ssm_output(tmp_path):
    run = tmp_path / "run"
    result = _evaluate(near_miss(tmp_path / "case"), run)
    assert result.infractions == [] and result.ds == 100.0  # a near miss, not a crash
    ssm = result.ssm
    assert ssm.file.startswith("ssm/") and (run / ssm.file).is_file()
    found = _extremes(run / ssm.file)
    assert ssm.conflicts == len(found) == 1
    assert ssm.min_ttc_s == min(t for t, _, _ in found if t is not None)
    assert ssm.max_drac == max(d for _, d, _ in found if d is not None)
    assert ssm.min_pet_s == min(p for _, _, p in found if p is not None)
    # all three measures past SUMO's default thresholds: TTC under 3 s, DRAC over 3 m/s^2, PET under 2 s
    assert ssm.min_ttc_s < 3.0 and ssm.max_drac > 3.0 and ssm.min_pet_s < 2.0
    assert (ssm.ttc_conflicts, ssm.drac_conflicts, ssm.pet_conflicts) == (1, 1, 1)


def test_the_device_only_observes(tmp_path):
    cfg = near_miss(tmp_path / "case")
    on = _evaluate(cfg, tmp_path / "on")
    off = _evaluate(cfg, tmp_path / "off", ssm={"enabled": False})
    assert off.ssm is None and not (tmp_path / "off" / "ssm").exists()
    assert on.ssm is not None and on.ssm.conflicts >= 1
    assert (on.ds, on.rc, on.sim_time_s, on.infractions, on.motion) == (off.ds, off.rc, off.sim_time_s,
                                                                        off.infractions, off.motion)


def test_an_ego_the_loop_adds_is_equipped(tmp_path):
    result = _evaluate(near_miss(tmp_path / "case"), tmp_path / "run", **PROBE)
    assert result.ssm.file.startswith("ssm/")
    assert result.ssm.conflicts == len(_extremes(tmp_path / "run" / result.ssm.file, ego="probe")) >= 1


def test_a_process_records_ssm_only_for_the_ego_it_equipped(tmp_path):
    # in this process: 'ego' and then 'probe', no run directory (a temporary output, removed once read)
    cfg = near_miss(tmp_path / "case")
    first = _in_process(cfg, Settings())
    second = _in_process(cfg, Settings(**PROBE))
    assert (first.ssm is not None) == ssm_measures("ego") and (second.ssm is not None) == ssm_measures("probe")
    assert first.ssm is None or second.ssm is None  # never figures measured on another vehicle
    assert first.ssm is None or (first.ssm.conflicts == 1 and first.ssm.file == "")
    assert not ssm_file(Settings().ssm, load_case(cfg).case_id, 1).exists()
    assert first.motion is not None and second.motion is not None
