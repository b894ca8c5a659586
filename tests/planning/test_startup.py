"""``toolwise plan`` imports only what planning needs.

Its whole-process time is measured against pyperplan's (``toolwise bench
plan``), and on small tasks start-up is most of it. This test counts modules,
not milliseconds: the ones listed here cost about 20 ms together and the plan
path has no use for them.
"""

import subprocess
import sys
from pathlib import Path

from toolwise.bench.plan import CARRY_DOMAIN, carry_problem_text

NOT_ON_THE_PLAN_PATH = ("dataclasses", "inspect", "typing", "json", "decimal", "numpy")


def test_plan_imports_nothing_it_does_not_use(tmp_path: Path):
    domain, problem = tmp_path / "carry.pddl", tmp_path / "carry-4.pddl"
    domain.write_text(CARRY_DOMAIN)
    problem.write_text(carry_problem_text(4))
    probe = (
        "import sys\n"
        "from toolwise.cli import main\n"
        f"code = main(['plan', {str(domain)!r}, {str(problem)!r}])\n"
        f"print(code, sorted(m for m in {NOT_ON_THE_PLAN_PATH!r} if m in sys.modules))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True
    ).stdout
    assert out.splitlines()[-1] == "0 []"
