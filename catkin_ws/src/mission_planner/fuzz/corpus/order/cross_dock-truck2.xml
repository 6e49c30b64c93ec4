<?xml version="1.0"?>
<!-- maps/make_samples.py: cross_dock -->
<truckOrder truck="Truck-2">
  <stop id="1">
    <pallet type="A" quantity="1"/>
    <pallet type="B" quantity="2"/>
  </stop>
</truckOrder>
