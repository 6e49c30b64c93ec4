<?xml version="1.0"?>
<!-- Table II, S2: Truck-1, one stop. -->
<truckOrder truck="Truck-1">
  <stop id="1">
    <pallet type="A" quantity="2"/>
    <pallet type="B" quantity="3"/>
    <pallet type="C" quantity="1"/>
  </stop>
</truckOrder>
