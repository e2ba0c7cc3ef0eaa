"""The examples of bindings/python/README.md run as written: every
```python block, each in a fresh namespace (the blocks hold their own
asserts)."""
import os
import re

import pytest

from helpers import BINDINGS

README = os.path.join(BINDINGS, "README.md")


def blocks():
    with open(README) as f:
        text = f.read()
    return re.findall(r"^```python\n(.*?)^```$", text, re.S | re.M)


BLOCKS = blocks()


def test_there_are_examples_of_the_three_ways():
    text = "\n".join(BLOCKS)
    assert len(BLOCKS) >= 4
    for need in ("zerotwo.Sampler(", "zerotwo.sample_2d(", "ZeroTwo(", "sobol02_owen("):
        assert need in text, need


@pytest.mark.parametrize("code", BLOCKS, ids=["block%d" % k for k in range(len(BLOCKS))])
def test_example_runs(code):
    if "scipy" in code:
        pytest.importorskip("scipy")
    exec(compile(code, README, "exec"), {"__name__": "readme_example"})
