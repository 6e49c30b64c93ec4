<?xml version="1.0"?>
<!-- Table II, S1: Truck-2, one stop. -->
<truckOrder truck="Truck-2">
  <stop id="1">
    <pallet type="A" quantity="3"/>
    <pallet type="B" quantity="1"/>
    <pallet type="C" quantity="2"/>
  </stop>
</truckOrder>
