"""The fish: the robot built on the ribbon, its actuators and its MJCF files.

``fish_model``: the design (head, fin, actuator, fluid coefficients) and the one builder,
``build_fish``, that the trial uses; ``actuators`` and ``pneumatics``: the drives (servo, and
the valve line into the chambers); ``export``: the robot file ``models/<fish>/fish.xml``
(no floor, water surface or light) and its tank ``scene.xml``.
"""
