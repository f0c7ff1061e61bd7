"""Hidden tests of the graded course (instructor side: never installed, never released).

``lessonNN.py`` holds one function ``exK(*answers)`` per exercise K of lesson NN, taking the names the
lesson's check cell passes (``lesson02.ex1(flexible_values)`` -> ``ex1(flexible_values)``). It returns
``None`` when the answer is right and raises :class:`common.Wrong` (an ``AssertionError``) otherwise.
``python lessons/tools/build.py --nbgrader COURSE`` inlines ``common.py`` and ``lessonNN.py`` into the
hidden part of each autograded test cell, so each module uses only numpy, scipy, the public ritzedu API
and the names of ``common.py``.
"""
