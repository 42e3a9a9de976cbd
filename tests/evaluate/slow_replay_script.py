"""Run ``cotmon eval`` with a deliberately slow replay monitor, so a test can kill it mid-run.

Not a test module: tests run it as a real subprocess.
"""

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
        time.sleep(self.delay_s)
        return self.inner.check(pair)


def factory(name, ctx):
    return Slow(make_replay("replay:gpt.f_llm_map_graph", ctx), float(sys.argv[1]))


register("slow-replay", factory, "replay with a delay (test only)")
sys.exit(main(sys.argv[2:]))
