"""The model stage: the symbolic measurement model (SymPy) of the service file's
device and stand — the rows of K, stand kinematics, Jacobians, the physical view —
and the apply model that turns raw readings back into physical vectors.
"""
