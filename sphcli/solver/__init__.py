from sphcli import kernel_cache  # noqa: F401  (numba's cache folder, before any kernel)
