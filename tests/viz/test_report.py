"""The report and its pictures, from a finished summary."""

from toolwise.motion.primitives import Displacement
from toolwise.motion.tools import Contact, ToolPrimitive
from toolwise.viz.plots import learning_curve, primitive_vectors
from toolwise.viz.report import write_report

PUSH = ToolPrimitive(
    "T1",
    "forward_fast",
    Contact(2, 0.0, 0.0),
    Displacement(0.1, 0, 0),
    Displacement(0.08, 0.01, 0.02),
    Displacement(0.01, 0.005, 0.01),
    3,
)


def summary():
    return {
        "problem": "stick-tube",
        "seed": 0,
        "strategy": "informative",
        "n_experiments": 2,
        "explanation": [
            {"kind": "action", "name": "pickup(stick1)", "t_start": 0.0, "t_end": 12.0},
            {
                "kind": "novel",
                "name": "novel_1(stick1,reward,tube1)",
                "t_start": 12.0,
                "t_end": 30.0,
                "effects": ["not in(reward,tube1)"],
                "tool": "stick1",
            },
        ],
        "primitives": [PUSH.to_json()],
        "experiments": [
            {
                "behaviour": "novel_1(stick1,reward,tube1)",
                "tool": "stick_a",
                "attributes": {
                    "stick": {"name": "stick_a", "length": 0.9, "width": 0.03, "colour": "red"},
                    "tube": {"name": "tube_a", "length": 0.5, "width": 0.1},
                },
                "label": 1,
                "reason": "it worked",
                "disagreement": 0.5,
                "frame": "experiments/x0.png",
            },
            {
                "tool": "stick_b",
                "attributes": {"stick": {"name": "stick_b", "length": 0.3, "width": 0.03}},
                "label": 0,
                "reason": "too short",
                "disagreement": 0.4,
            },
        ],
        "novel_actions": [
            {
                "name": "stick_out_of_tube",
                "parameters": ["Stick - stick", "Box - box", "Tube - tube"],
                "precondition": ["holding(robot,Stick)", "length(Stick) > length(Tube)"],
                "effects": ["not in(Box,Tube)"],
                "clause": [
                    "useful(E) :- stick(E,S), tube(E,T), length(S,Ls), length(T,Lt), Ls > Lt"
                ],
                "pddl": "(:action stick_out_of_tube ...)",
            }
        ],
        "solved": [
            {"seed": 1, "answer": "solved", "tried": ["stick1"], "plan": ["pickup(stick1)"]}
        ],
        "videos": {},
        "timings": {"observe_s": 1.0, "experiment_s": 20.0, "total_s": 30.0},
    }


def test_report_has_every_section(tmp_path):
    learning_curve({"informative": [0.5, 1.0]}, tmp_path / "curve.png", "curve")
    primitive_vectors([PUSH], tmp_path / "primitives.png", "primitives")
    assert (tmp_path / "curve.png").stat().st_size > 1000
    assert (tmp_path / "primitives.png").stat().st_size > 1000
    path = write_report(
        tmp_path, summary(), {"curve": ["curve.png"], "primitives": ["primitives.png"]}
    )
    text = path.read_text()
    for heading in (
        "## The demonstration and its explanation",
        "## How the tool moves the object",
        "## Experiments",
        "## What was learned",
        "## Using it on new instances",
        "## Timings",
    ):
        assert heading in text
    assert "![learning curve](curve.png)" in text and "![tool primitives](primitives.png)" in text
    assert (
        "| 1 | novel_1(stick1,reward,tube1) | stick stick_a: length 0.900, width 0.030, red; "
        "tube tube_a: length 0.500, width 0.100 | worked |"
    ) in text
    assert "Ls > Lt." in text and "novel_1(stick1,reward,tube1)" in text


def test_where_the_trials_saw_how_the_objects_lay_each_row_says_so(tmp_path):
    s = summary()
    s["experiments"][0]["pose"] = ["toward(hook,tube)"]
    s["experiments"][1]["pose"] = []
    text = write_report(tmp_path, s, {}).read_text()
    assert "tube tube_a: length 0.500, width 0.100; as set up, toward(hook,tube) | worked |" in text
    assert "length 0.300, width 0.030; as set up, no pose relation | failed |" in text


def test_nothing_learned_says_so(tmp_path):
    s = summary()
    s["novel_actions"] = []
    s["solved"] = []
    text = write_report(tmp_path, s, {}).read_text()
    assert "No clause separated" in text
