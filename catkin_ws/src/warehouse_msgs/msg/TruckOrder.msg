# A truck order as text: the XML of an order file (orders/*.xml, mission_planner's README), for orders that come
# while the fleet runs.
string source   # names the order in errors and logs: its file name, or who sent it
string xml      # <truckOrder truck="Truck-1"><stop id="1"><pallet type="A" quantity="2"/></stop></truckOrder>
