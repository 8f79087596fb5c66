"""Driver files: DriverParams fields in a [driver] table (vehicle.driver.load_driver_params)."""
