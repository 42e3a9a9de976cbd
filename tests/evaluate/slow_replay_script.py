"""Run ``cotmon eval`` with a deliberately slow replay monitor, so a test can kill it mid-run.

``HOLD_AFTER=N`` in the environment makes every check after the N-th hang, so the kill lands mid-run
however fast or slow the machine is. Not a test module: tests run it as a real subprocess.
"""

import itertools
import os
import sys
import time

from cotmon.cli.main import main
from cotmon.monitors.base import register
from cotmon.monitors.replay import make_replay


class Slow:
    def __init__(self, inner, delay_s):
        self.inner, self.delay_s = inner, delay_s
        self.name, self.needs_scene = "slow-replay", False

    @property
    def spec(self):
        return self.inner.spec.model_copy(update={"name": self.name})

    def check(self, pair):
        if next(_CHECKS) > _HOLD_AFTER:
            while True:  # until the test kills the process
                time.sleep(1)
        time.sleep(self.delay_s)
        return self.inner.check(pair)


_CHECKS = itertools.count(1)  # next() on a count is atomic under the GIL
_HOLD_AFTER = int(os.environ.get("HOLD_AFTER", "0")) or float("inf")


def factory(name, ctx):
    return Slow(make_replay("replay:gpt.f_llm_map_graph", ctx), float(sys.argv[1]))


register("slow-replay", factory, "replay with a delay (test only)")
sys.exit(main(sys.argv[2:]))
