<?xml version="1.0"?>
<!-- maps/make_samples.py: two_rooms -->
<truckOrder truck="Truck-1">
  <stop id="1">
    <pallet type="A" quantity="2"/>
    <pallet type="B" quantity="2"/>
  </stop>
  <stop id="2">
    <pallet type="C" quantity="2"/>
  </stop>
</truckOrder>
