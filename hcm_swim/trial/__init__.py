"""The runs: the clip's snap experiment and the fish's speed trial.

``mechanism``: assemble, settle and snap a clip in its medium, with ``metrics``; ``swim``: the
speed trial (the rollout loop, the steady state), with ``analysis`` (speed, tail kinematics,
Strouhal) and ``effort`` (actuator power, cost of transport).
"""
