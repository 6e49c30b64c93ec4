<?xml version="1.0"?>
<!-- ode_faults.test: S1's Truck-2 cut to 4 pallets (the faults all land in the first 450 s; S1 in full is ode_s1's). -->
<truckOrder truck="Truck-2">
  <stop id="1">
    <pallet type="A" quantity="2"/>
    <pallet type="B" quantity="1"/>
    <pallet type="C" quantity="1"/>
  </stop>
</truckOrder>
