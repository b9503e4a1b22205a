import sys, numpy as np, netCDF4
ds = netCDF4.Dataset(sys.argv[1])
t = ds['time'][:]; labels = list(ds['mode'][:]); q = ds['modal_coordinate'][:]
k = labels.index('vertical_bending_2node'); y = q[:, k] - np.mean(q[len(t)//2:, k])
up = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
tz = t[up] - y[up] * (t[up+1] - t[up]) / (y[up+1] - y[up])
per = np.diff(tz)
print("dry", ds['dry_frequency'][:], "wet estimate", ds['wet_frequency_estimate'][:])
print("zero-crossing periods", np.round(per, 4)); print("wet 2-node frequency %.4f Hz (mean of %d periods)" % (1/np.mean(per), len(per)))
pk = [abs(y[i]) for i in range(1, len(y)-1) if abs(y[i]) >= abs(y[i-1]) and abs(y[i]) >= abs(y[i+1])]
