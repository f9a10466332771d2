"""The DISCON library: the avrSWAP record map, the compiled step, the library's Python entry, its build and C sources."""
