# NaN is not a duration
duration_s: .nan
