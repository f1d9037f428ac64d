import sys, h5py  # Debian: apt-get install python3-h5py
with h5py.File(sys.argv[1], "r") as f:
    classes = [c.decode() if isinstance(c, bytes) else c for c in f.attrs["class_names"]]
    ep = f["episode_00000"]
    images = ep["image"][:]    # uint8 [T, H, W, 3], the frame seen before each step
    actions = ep["action"][:]  # float32 [T, 3]: steer, throttle, lock
    terrain = [classes[k] for k in ep["terrain"][:]]  # class under the chassis after each step
    print(images.shape, actions.shape, terrain[:3], f.attrs["camera_K"].shape, ep.attrs["end_reason"])
