"""Who owns a Sampler's C handle (issue 13, items 2 and 3): copies and
pickles are refused with a clear TypeError (two owners of one handle
freed it twice), and close() from another thread during a call ends in
ZeroTwoError(ERR_BAD_STATE) in that thread, not in a use-after-free (the
call in progress holds a reference to the handle, which is destroyed
when the last reference goes).

The threaded cases run in a fresh interpreter (a heap corruption there
kills that process, not the test run).  Under ZEROTWO_ASAN_PRELOAD (the
ASan runtime to LD_PRELOAD, with ZEROTWO_LIBRARY an ASan build of the
library: `make check-python-asan`) every case runs under ASan, where a
use-after-free is a report and a non-zero exit, not luck."""
import copy
import gc
import os
import pickle

import pytest

import zerotwo
from zerotwo import Sampler, ZeroTwoError

from helpers import BINDINGS, run_python


@pytest.mark.parametrize("mode", ["pixel", "pbrt3"])
@pytest.mark.parametrize("how", [copy.copy, copy.deepcopy, pickle.dumps,
                                 lambda s: pickle.dumps(s, protocol=0)])
def test_copies_and_pickles_are_refused(mode, how):
    s = Sampler(spp=8, mode=mode)
    s.start_pixel(1, 2)
    before = s.get_2d()
    with pytest.raises(TypeError, match="cannot be (copied|pickled).*Sampler.clone"):
        how(s)
    # Nothing changed: the sampler is whole and still the only owner.
    s.set_sample_number(0)
    assert s.get_2d() == before
    s.close()


def test_containers_of_samplers_are_refused_too():
    s = Sampler()
    with pytest.raises(TypeError):
        copy.deepcopy({"sampler": s})
    with pytest.raises(TypeError):
        pickle.dumps([s])
    s.close()


def test_the_old_double_free_cannot_happen():
    # 1.0: copy.copy gave a second owner; deleting both freed the handle
    # twice (ASan: heap-use-after-free in zt_sampler_destroy), and with
    # the normal allocator a new sampler reusing the block was freed
    # behind its owner's back.  Now the copy is refused; a clone owns its
    # own handle, and the original keeps its values after a clone dies.
    code = ("import copy, gc, zerotwo\n"
            "s = zerotwo.Sampler(spp=16, seed=3)\n"
            "s.start_pixel(0, 0); ref = s.pixel_2d(0).tobytes()\n"
            "try:\n"
            "    copy.copy(s)\n"
            "    raise SystemExit('copied')\n"
            "except TypeError:\n"
            "    pass\n"
            "for k in range(200):\n"
            "    c = s.clone(k); c.start_pixel(0, 0); c.pixel_2d(0); del c; gc.collect()\n"
            "    t = zerotwo.Sampler(spp=16, seed=3)\n"
            "    assert s.pixel_2d(0).tobytes() == ref\n"
            "    del t\n"
            "s.close(); print('ok')\n")
    rc, out, err = _run(code)
    assert rc == 0 and out.strip() == "ok", err


# A thread sits in long C calls (pixel_2d of 2^20 samples, a few ms each)
# while the main thread closes the sampler; the worker must end in
# ERR_BAD_STATE.  Repeated with the close landing at different moments.
THREADED = r'''
import sys, threading, time, zerotwo
results = []
def work(s, started):
    n = 0
    try:
        while True:
            s.pixel_2d(n %% 4)
            n += 1
            started.set()
    except zerotwo.ZeroTwoError as e:
        results.append((e.status, n))
    except BaseException as e:
        results.append((repr(e), n))
for k in range(%(rounds)d):
    s = zerotwo.Sampler(spp=1 << 20, mode=%(mode)r)
    s.start_pixel(k, 0)
    started = threading.Event()
    t = threading.Thread(target=work, args=(s, started))
    t.start()
    started.wait()
    time.sleep(0.0005 * (k %% 7))
    s.close()
    t.join()
    assert s.closed
bad = [r for r in results if r[0] != zerotwo.ERR_BAD_STATE]
assert len(results) == %(rounds)d and not bad, results
print("ok", len(results))
'''


@pytest.mark.parametrize("mode", ["pixel", "pbrt3"])
def test_close_during_a_call_in_another_thread(mode):
    rounds = 12 if mode == "pixel" else 4  # pbrt3 at 2^20 spp: slower calls
    rc, out, err = _run(THREADED % {"rounds": rounds, "mode": mode})
    assert rc == 0 and out.split() == ["ok", str(rounds)], (rc, out, err)
    assert "AddressSanitizer" not in err and "corrupted" not in err, err


def test_close_during_per_sample_calls():
    # Short calls (get_2d, start_next_sample) in a tight loop: the close
    # lands between or during them; either way the worker's next call
    # raises ERR_BAD_STATE.
    code = r'''
import threading, zerotwo
out = []
def work(s, go):
    go.set()
    try:
        while True:
            s.get_2d(); s.get_1d()
            if not s.start_next_sample():
                s.start_pixel(0, 0)
    except zerotwo.ZeroTwoError as e:
        out.append(e.status)
for k in range(50):
    s = zerotwo.Sampler(spp=64)
    s.start_pixel(0, 0)
    go = threading.Event()
    t = threading.Thread(target=work, args=(s, go)); t.start(); go.wait()
    s.close(); t.join()
assert out == [zerotwo.ERR_BAD_STATE] * 50, out
print("ok")
'''
    rc, out, err = _run(code)
    assert rc == 0 and out.strip() == "ok", (rc, out, err)


def _run(code):
    env = {}
    if zerotwo.__file__.startswith(BINDINGS):
        env["PYTHONPATH"] = BINDINGS
    asan = os.environ.get("ZEROTWO_ASAN_PRELOAD")
    if asan:
        env["LD_PRELOAD"] = asan
        env["ASAN_OPTIONS"] = "detect_leaks=0:abort_on_error=0:exitcode=99"
    return run_python(code, env=env)


def test_close_frees_the_handle_now_or_when_the_call_returns(monkeypatch):
    import ctypes
    import threading
    from zerotwo import _capi
    freed = []  # addresses of the handles destroyed (any sampler's)
    real = _capi.OwnedSampler._destroy
    monkeypatch.setattr(_capi.OwnedSampler, "_destroy", staticmethod(
        lambda h: (freed.append(ctypes.c_void_p.from_buffer(h).value), real(h))))

    def addr(s):  # (not ctypes.cast: its result keeps a reference to the handle)
        return ctypes.c_void_p.from_buffer(s._handle).value

    s = Sampler(spp=8)
    c = s.clone(1)
    a, b = addr(s), addr(c)
    del freed[:]
    s.close()
    assert freed.count(a) == 1  # no call in progress: at once
    s.close()
    assert freed.count(a) == 1  # idempotent
    del c
    gc.collect()
    assert freed.count(b) == 1
    # During a call in another thread: when that call returns.  (Counts
    # start again: the allocator may reuse an address.)
    del freed[:]
    s = Sampler(spp=1 << 21)
    s.start_pixel(0, 0)
    a = addr(s)
    go = threading.Event()
    t = threading.Thread(target=lambda: (go.set(), s.pixel_2d(0)))
    t.start()
    go.wait()
    s.close()
    t.join()
    assert freed.count(a) == 1 and s.closed


def test_close_during_array_gets():
    # get_*_array copy the array out of the handle after the C call: the
    # handle must stay alive until the copy is made.
    code = r'''
import threading, zerotwo
out = []
def work(s, go):
    go.set()
    try:
        while True:
            s.get_2d_array(1 << 12); s.get_1d_array(1 << 12)
            if not s.start_next_sample():
                s.start_pixel(0, 0)
    except zerotwo.ZeroTwoError as e:
        out.append(e.status)
for k in range(40):
    s = zerotwo.Sampler(spp=4)
    s.request_2d_array(1 << 12); s.request_1d_array(1 << 12)
    s.start_pixel(0, 0)
    go = threading.Event()
    t = threading.Thread(target=work, args=(s, go)); t.start(); go.wait()
    s.close(); t.join()
assert out == [zerotwo.ERR_BAD_STATE] * 40, out
print("ok")
'''
    rc, out, err = _run(code)
    assert rc == 0 and out.strip() == "ok", (rc, out, err)
    assert "AddressSanitizer" not in err, err
