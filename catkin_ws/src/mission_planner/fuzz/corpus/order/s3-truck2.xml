<?xml version="1.0"?>
<!-- Table II, S3: Truck-2 makes three stops; loading is last-in first-out (stop 3 first). -->
<truckOrder truck="Truck-2">
  <stop id="1">
    <pallet type="A" quantity="1"/>
    <pallet type="B" quantity="1"/>
  </stop>
  <stop id="2">
    <pallet type="A" quantity="1"/>
    <pallet type="C" quantity="2"/>
  </stop>
  <stop id="3">
    <pallet type="A" quantity="1"/>
  </stop>
</truckOrder>
