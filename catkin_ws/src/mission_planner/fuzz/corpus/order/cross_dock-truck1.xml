<?xml version="1.0"?>
<!-- maps/make_samples.py: cross_dock -->
<truckOrder truck="Truck-1">
  <stop id="1">
    <pallet type="A" quantity="2"/>
    <pallet type="B" quantity="1"/>
  </stop>
  <stop id="2">
    <pallet type="B" quantity="1"/>
  </stop>
</truckOrder>
