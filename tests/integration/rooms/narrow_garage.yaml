# A test building, 14 x 10 m: an office (north) and a garage (south) behind a
# closed door. The car leaves strips of about 1 m around it and no space a
# door's width across: the garage is no room to a segmentation that only
# looks for rooms wider than a doorway. The robots start in the office.
name: narrow_garage
size: [14.0, 10.0]
walls:
  - [[0,0],[14,0],[14,10],[0,10],[0,0]]
  # the office's south wall, garage door 8.5..9.5
  - [[0,4],[8.5,4]]
  - [[9.5,4],[14,4]]
  - [[6,0],[6,4]]
  - [[6,4],[6,7.5]]
  - [[6,8.5],[6,10]]
doors:
  - {id: garage_door, segment: [[8.5,4],[9.5,4]], state: closed}
  - {id: store_door, segment: [[6,7.5],[6,8.5]], state: open}
rooms:
  - {name: garage, type: Garage, polygon: [[6,0],[14,0],[14,4],[6,4]]}
  - {name: office, type: Office, polygon: [[6,4],[14,4],[14,10],[6,10]]}
  - {name: store, type: Storage Room, polygon: [[0,4],[6,4],[6,10],[0,10]]}
objects:
  - {name: car, class: car, position: [9.8, 1.95], size: [5.6, 1.9], height: 1.4, color: blue}
  - {name: toolbox, class: toolbox, position: [13.5, 3.6], size: [0.6, 0.35], height: 0.4}
  - {name: desk, class: desk, position: [10.0, 9.5], size: [1.4, 0.7], height: 0.75}
  - {name: office_chair, class: chair, position: [10.0, 8.7], size: [0.5, 0.5], height: 0.9}
  - {name: shelf, class: bookshelf, position: [0.4, 6.0], size: [0.5, 1.6], height: 1.9}
robots:
  - {id: 0, start: [11.0, 6.5, 0.0]}
  - {id: 1, start: [12.0, 6.5, 0.0]}
  - {id: 2, start: [11.5, 7.6, 0.0]}
mission:
  instruction: "Check the garage."
  success:
    rooms: [garage]
    doors_opened: [garage_door]
  budget_s: 400
