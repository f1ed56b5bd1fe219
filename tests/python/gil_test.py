#!/usr/bin/python3
"""femesh.mesh releases the GIL: two Python threads meshing at once take less
than 1.6 times as long as one, and their library calls run at the same time.

What this proves on a 2-core machine: each call is limited to one thread of
oneTBB (threads=1), so one call keeps one core busy and leaves the other
idle. If the call held the GIL, the second thread could not enter the library
until the first left it: two calls would take 2x one. With the GIL released,
both run on their own core at once: about 1x. Without threads=1 each call
would already use both cores through TBB's pool, and two calls would take
about 2x one whether the GIL was released or not: the test would measure the
cores, not the GIL.

Timing needs two free cores. A machine shared by others may not give this
process a second core's worth (the scheduler shares the CPU between sessions,
not threads): then even hashlib, which surely releases the GIL, takes about
2x for two threads. The reference is measured first; when it is above 1.3 the
timing cannot show anything and is reported, not asserted. What is asserted
always does not depend on the cores: the two calls' phases overlap in time
(the progress callback stamps them: with the GIL held, the second call could
not start its first phase before the first call had finished its last), and
a pure-Python thread keeps running during a call. The results must equal one
call's, bit for bit. Best of three runs of each.
"""
import hashlib
import threading
import time

import numpy as np

import femesh
import python_support


def timed(fn):
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def in_two_threads(fn):
    ts = [threading.Thread(target=fn, args=(i,)) for i in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()


def two_thread_ratio(fn, runs=3):
    """Best time of fn(i) in two threads at once over the best of fn(0) alone."""
    one = min(timed(lambda: fn(0)) for _ in range(runs))
    two = min(timed(lambda: in_two_threads(fn)) for _ in range(runs))
    return two / one, one, two


class GilReleased(python_support.TempDirCase):
    def setUp(self):
        super().setUp()
        self.surface = femesh.sample_phalanx()
        self.size = 2.0

    def mesh(self, progress=None):
        return femesh.mesh(self.surface, element_size=self.size, threads=1, progress=progress)

    def test_two_threads_mesh_at_once(self):
        # A mesh big enough to take about a second on one thread.
        while timed(self.mesh) < 0.8 and self.size > 0.7:
            self.size *= 0.8
        reference = self.mesh()
        results = [None, None]

        def work(i):
            results[i] = self.mesh()

        data = bytes(64 << 20)
        machine, _, _ = two_thread_ratio(lambda i: hashlib.sha256(data).digest())
        ratio, one, two = two_thread_ratio(work)
        print(f"element size {self.size:.2f} mm, {len(reference.hexes)} hexes: one call "
              f"{one:.2f} s, two at once {two:.2f} s, ratio {ratio:.2f} "
              f"(hashlib's ratio on this machine now: {machine:.2f})")
        if machine < 1.3:
            self.assertLess(ratio, 1.6)
        else:
            print("the machine gives this process no second core now: timing not asserted")
        for r in results:
            self.assertTrue(np.array_equal(r.points, reference.points))
            self.assertTrue(np.array_equal(r.hexes, reference.hexes))

    def test_calls_overlap_in_time(self):
        stamps = [[], []]

        def work(i):
            self.mesh(progress=lambda message: stamps[i].append(time.perf_counter()))

        in_two_threads(work)
        (a0, a1), (b0, b1) = [(min(s), max(s)) for s in stamps]
        overlap = min(a1, b1) - max(a0, b0)
        shorter = min(a1 - a0, b1 - b0)
        print(f"the calls' phases overlap {overlap:.2f} s of the shorter call's {shorter:.2f} s")
        self.assertGreater(overlap, 0.5 * shorter)

    def test_python_runs_during_a_call(self):
        counts, stop = [0], threading.Event()

        def count():
            while not stop.is_set():
                counts[0] += 1

        t = threading.Thread(target=count)
        t.start()
        during = []
        self.mesh(progress=lambda message: during.append(counts[0]))
        stop.set()
        t.join()
        # The counter advanced between the first and the last phase message.
        self.assertGreater(during[-1] - during[0], 1000)

    def test_thread_count_does_not_change_the_mesh(self):
        a = femesh.mesh(self.surface, element_size=2.5, threads=1)
        b = femesh.mesh(self.surface, element_size=2.5)
        self.assertTrue(np.array_equal(a.points, b.points))
        self.assertTrue(np.array_equal(a.hexes, b.hexes))


if __name__ == "__main__":
    python_support.main()
