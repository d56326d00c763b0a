"""The ribbon: the HCM clip and the reference strip as elastic bodies.

Geometry and materials (SI), the paper's closed-form theory (Eq. 1-3), the two representations of
the ribbon (``articulated``: rigid segments on elastic hinges, the default; ``clip_model``: the
flex rod), the strip body of the mono-stable reference, the shell clip of the cross-checks, and
the assembly that closes the flat kinked ribbon into its prestressed state (cached).
"""
