"""One package per scene of the paper. A scene is a deck (or a pair of decks) in ``inputs/``
built from the layers there, plus a package here that runs it (:func:`tunica.runner.run_deck`)
and reads its results.

- :mod:`tunica.scenes.stretch`: uniaxial stretch tests (paper section 4.1), decks
  ``stretch_circ.in`` and ``stretch_axial.in``.
- :mod:`tunica.scenes.opening`: residual stress and opening angles (paper section 4.3),
  decks ``opening_ring.in`` and ``opening_strip.in``.

To add a scene: a deck in ``inputs/`` that includes the layers it needs and declares its own
variables with ``tunica param``, a package ``tunica/scenes/<name>/`` with ``DECKS`` (the deck
files), ``run(...)`` and ``load(...)`` (see the stretch package), and a line in ``SCENES`` below.
"""

from __future__ import annotations

#: scene name -> module
SCENES = {"stretch": "tunica.scenes.stretch", "opening": "tunica.scenes.opening",
          "stent": "tunica.scenes.stent"}
