"""Hand-held calibration (Tedaldi, Pretto, Menegatti, ICRA 2014; imu_tk): no stand.

The accelerometer triad is fitted from the static faces (each face's orientation
unknown: the norm of the specific force is local g), then the gyro triad by
requiring that the integrated calibrated rate of every turn carries the gravity
direction of the static position before it into the one after it. Both come out
as strapcal's K rows (`n = K·[1, a]`, `n = K·[1, ω]`) with their combined
covariance from one error model: white noise from the static first differences,
the gyro biases' noise over the initial rest (and the Earth rate as noise where
the stand has one), and every turn's integrated noise.

`samples` gathers the run, `accel` and `gyro` fit the two triads, `so3` holds the
rotation algebra, `rows` turns the fits into `ChannelFit`s.
"""
