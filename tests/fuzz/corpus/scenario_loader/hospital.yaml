# A hospital floor, 44 x 20 m. A 3 m corridor (y 8.5..11.5) runs east-west
# with rooms on both sides: wards, offices, storage, a meeting room, a waiting
# room and one restroom. The robots start in the reception at the west end;
# the restroom is near the east end of the south side. The storage room is
# closed.
name: hospital
size: [44.0, 20.0]
walls:
  - [[0,0],[44,0],[44,20],[0,20],[0,0]]
  # south side of the corridor (y = 8.5): reception opening 2.5..5.5, then one door per room
  - [[0,8.5],[2.5,8.5]]
  - [[5.5,8.5],[11,8.5]]
  - [[12.2,8.5],[18,8.5]]
  - [[19.2,8.5],[24.5,8.5]]
  - [[25.7,8.5],[30,8.5]]
  - [[31.2,8.5],[35,8.5]]
  - [[36.2,8.5],[40.5,8.5]]
  - [[41.7,8.5],[44,8.5]]
  - [[8,0],[8,8.5]]
  - [[15,0],[15,8.5]]
  - [[22,0],[22,8.5]]
  - [[28,0],[28,8.5]]
  - [[33,0],[33,8.5]]
  - [[38,0],[38,8.5]]
  # north side of the corridor (y = 11.5): waiting room opening 29..31
  - [[0,11.5],[3,11.5]]
  - [[4.2,11.5],[10,11.5]]
  - [[11.2,11.5],[16.5,11.5]]
  - [[17.7,11.5],[22.5,11.5]]
  - [[23.7,11.5],[29,11.5]]
  - [[31,11.5],[36,11.5]]
  - [[37.2,11.5],[41,11.5]]
  - [[42.2,11.5],[44,11.5]]
  - [[7,11.5],[7,20]]
  - [[14,11.5],[14,20]]
  - [[20,11.5],[20,20]]
  - [[26,11.5],[26,20]]
  - [[34,11.5],[34,20]]
  - [[39,11.5],[39,20]]
doors:
  - {id: ward_a_door, segment: [[11,8.5],[12.2,8.5]], state: open}
  - {id: ward_b_door, segment: [[18,8.5],[19.2,8.5]], state: open}
  - {id: office_door, segment: [[24.5,8.5],[25.7,8.5]], state: open}
  - {id: storage_door, segment: [[30,8.5],[31.2,8.5]], state: closed}
  - {id: restroom_door, segment: [[35,8.5],[36.2,8.5]], state: open}
  - {id: ward_c_door, segment: [[40.5,8.5],[41.7,8.5]], state: open}
  - {id: ward_d_door, segment: [[3,11.5],[4.2,11.5]], state: open}
  - {id: ward_e_door, segment: [[10,11.5],[11.2,11.5]], state: open}
  - {id: meeting_door, segment: [[16.5,11.5],[17.7,11.5]], state: open}
  - {id: office_2_door, segment: [[22.5,11.5],[23.7,11.5]], state: open}
  - {id: pharmacy_door, segment: [[36,11.5],[37.2,11.5]], state: open}
  - {id: ward_f_door, segment: [[41,11.5],[42.2,11.5]], state: open}
rooms:
  - {name: reception, type: Reception, polygon: [[0,0],[8,0],[8,8.5],[0,8.5]]}
  - {name: ward_a, type: Ward, polygon: [[8,0],[15,0],[15,8.5],[8,8.5]]}
  - {name: ward_b, type: Ward, polygon: [[15,0],[22,0],[22,8.5],[15,8.5]]}
  - {name: office, type: Office, polygon: [[22,0],[28,0],[28,8.5],[22,8.5]]}
  - {name: storage, type: Storage Room, polygon: [[28,0],[33,0],[33,8.5],[28,8.5]]}
  - {name: restroom, type: Toilet, polygon: [[33,0],[38,0],[38,8.5],[33,8.5]]}
  - {name: ward_c, type: Ward, polygon: [[38,0],[44,0],[44,8.5],[38,8.5]]}
  - {name: corridor, type: Corridor, polygon: [[0,8.5],[44,8.5],[44,11.5],[0,11.5]]}
  - {name: ward_d, type: Ward, polygon: [[0,11.5],[7,11.5],[7,20],[0,20]]}
  - {name: ward_e, type: Ward, polygon: [[7,11.5],[14,11.5],[14,20],[7,20]]}
  - {name: meeting_room, type: Meeting Room, polygon: [[14,11.5],[20,11.5],[20,20],[14,20]]}
  - {name: office_2, type: Office, polygon: [[20,11.5],[26,11.5],[26,20],[20,20]]}
  - {name: waiting_room, type: Waiting Room, polygon: [[26,11.5],[34,11.5],[34,20],[26,20]]}
  - {name: pharmacy, type: Storage Room, polygon: [[34,11.5],[39,11.5],[39,20],[34,20]]}
  - {name: ward_f, type: Ward, polygon: [[39,11.5],[44,11.5],[44,20],[39,20]]}
objects:
  # reception
  - {name: reception_desk, class: desk, position: [4.0, 2.0], size: [2.0, 0.8], height: 0.9}
  - {name: reception_chair, class: chair, position: [4.0, 1.2], size: [0.5, 0.5], height: 0.9}
  - {name: reception_plant, class: plant, position: [0.5, 0.5], size: [0.5, 0.5], height: 1.2}
  - {name: reception_seat_1, class: chair, position: [7.5, 3.0], size: [0.5, 0.5], height: 0.9}
  - {name: reception_seat_2, class: chair, position: [7.5, 4.0], size: [0.5, 0.5], height: 0.9}
  # ward_a
  - {name: bed_a1, class: hospital_bed, position: [9.5, 1.2], size: [1.0, 2.1], height: 0.8}
  - {name: bed_a2, class: hospital_bed, position: [11.5, 1.2], size: [1.0, 2.1], height: 0.8}
  - {name: bed_a3, class: hospital_bed, position: [13.5, 1.2], size: [1.0, 2.1], height: 0.8}
  - {name: iv_stand_a, class: iv_stand, position: [10.5, 2.7], size: [0.4, 0.4], height: 1.8}
  - {name: cart_a, class: medical_cart, position: [14.5, 6.0], size: [0.5, 0.8], height: 1.0}
  # ward_b
  - {name: bed_b1, class: hospital_bed, position: [16.5, 1.2], size: [1.0, 2.1], height: 0.8}
  - {name: bed_b2, class: hospital_bed, position: [18.5, 1.2], size: [1.0, 2.1], height: 0.8}
  - {name: bed_b3, class: hospital_bed, position: [20.5, 1.2], size: [1.0, 2.1], height: 0.8}
  - {name: iv_stand_b, class: iv_stand, position: [17.5, 2.7], size: [0.4, 0.4], height: 1.8}
  - {name: wheelchair_b, class: wheelchair, position: [21.3, 6.5], size: [0.6, 0.7], height: 0.9}
  # office
  - {name: office_desk, class: desk, position: [25.0, 1.0], size: [1.6, 0.8], height: 0.75}
  - {name: office_computer, class: computer, position: [25.0, 0.9], size: [0.5, 0.3], height: 1.2}
  - {name: office_chair, class: chair, position: [25.0, 2.0], size: [0.5, 0.5], height: 0.9}
  - {name: office_bookshelf, class: bookshelf, position: [27.6, 4.0], size: [0.5, 1.8], height: 1.9}
  - {name: office_cabinet, class: cabinet, position: [22.5, 6.0], size: [0.6, 0.8], height: 1.0}
  # storage
  - {name: storage_cabinet, class: cabinet, position: [28.5, 2.0], size: [0.6, 1.2], height: 1.8}
  - {name: crate_1, class: crate, position: [31.0, 1.0], size: [0.8, 0.8], height: 0.8}
  - {name: crate_2, class: crate, position: [32.3, 1.0], size: [0.8, 0.8], height: 0.8}
  - {name: barrel, class: barrel, position: [30.0, 5.0], size: [0.6, 0.6], height: 1.0}
  # restroom
  - {name: toilet, class: toilet, position: [37.5, 1.0], size: [0.45, 0.7], height: 0.45}
  - {name: restroom_sink, class: sink, position: [33.5, 4.0], size: [0.5, 0.6], height: 0.9}
  # ward_c
  - {name: bed_c1, class: hospital_bed, position: [40.0, 1.2], size: [1.0, 2.1], height: 0.8}
  - {name: bed_c2, class: hospital_bed, position: [42.5, 1.2], size: [1.0, 2.1], height: 0.8}
  - {name: stretcher, class: stretcher, position: [43.4, 6.0], size: [0.6, 2.0], height: 0.9}
  # corridor
  - {name: corridor_wheelchair, class: wheelchair, position: [43.4, 10.0], size: [0.6, 0.7], height: 0.9}
  - {name: fire_extinguisher, class: fire_extinguisher, position: [20.9, 8.8], size: [0.3, 0.3], height: 0.6}
  - {name: corridor_cart, class: medical_cart, position: [33.5, 11.1], size: [0.8, 0.5], height: 1.0}
  # ward_d
  - {name: bed_d1, class: hospital_bed, position: [1.5, 18.8], size: [1.0, 2.1], height: 0.8}
  - {name: bed_d2, class: hospital_bed, position: [3.5, 18.8], size: [1.0, 2.1], height: 0.8}
  - {name: bed_d3, class: hospital_bed, position: [5.5, 18.8], size: [1.0, 2.1], height: 0.8}
  - {name: iv_stand_d, class: iv_stand, position: [2.5, 17.2], size: [0.4, 0.4], height: 1.8}
  # ward_e
  - {name: bed_e1, class: hospital_bed, position: [8.5, 18.8], size: [1.0, 2.1], height: 0.8}
  - {name: bed_e2, class: hospital_bed, position: [10.5, 18.8], size: [1.0, 2.1], height: 0.8}
  - {name: bed_e3, class: hospital_bed, position: [12.5, 18.8], size: [1.0, 2.1], height: 0.8}
  - {name: monitor_e, class: monitor, position: [13.6, 15.0], size: [0.4, 0.3], height: 1.4}
  # meeting_room
  - {name: meeting_table, class: table, position: [17.0, 16.0], size: [2.4, 1.2], height: 0.75}
  - {name: meeting_chair_1, class: chair, position: [15.4, 16.0], size: [0.5, 0.5], height: 0.9}
  - {name: meeting_chair_2, class: chair, position: [18.6, 16.0], size: [0.5, 0.5], height: 0.9}
  - {name: meeting_chair_3, class: chair, position: [17.0, 17.2], size: [0.5, 0.5], height: 0.9}
  - {name: meeting_chair_4, class: chair, position: [17.0, 14.8], size: [0.5, 0.5], height: 0.9}
  - {name: whiteboard, class: whiteboard, position: [19.85, 16.0], size: [0.1, 1.6], height: 2.0}
  # office_2
  - {name: office_2_desk, class: desk, position: [23.0, 19.2], size: [1.6, 0.8], height: 0.75}
  - {name: office_2_chair, class: chair, position: [23.0, 18.2], size: [0.5, 0.5], height: 0.9}
  - {name: laptop, class: laptop, position: [23.0, 19.2], size: [0.35, 0.25], height: 0.8}
  - {name: office_2_bookshelf, class: bookshelf, position: [20.4, 15.5], size: [0.5, 1.8], height: 1.9}
  # waiting_room
  - {name: waiting_chair_1, class: chair, position: [27.5, 19.5], size: [0.5, 0.5], height: 0.9}
  - {name: waiting_chair_2, class: chair, position: [28.5, 19.5], size: [0.5, 0.5], height: 0.9}
  - {name: waiting_chair_3, class: chair, position: [29.5, 19.5], size: [0.5, 0.5], height: 0.9}
  - {name: waiting_chair_4, class: chair, position: [30.5, 19.5], size: [0.5, 0.5], height: 0.9}
  - {name: waiting_chair_5, class: chair, position: [31.5, 19.5], size: [0.5, 0.5], height: 0.9}
  - {name: waiting_plant, class: plant, position: [33.5, 19.5], size: [0.5, 0.5], height: 1.2}
  - {name: waiting_table, class: table, position: [29.5, 16.0], size: [1.2, 0.6], height: 0.5}
  # pharmacy
  - {name: pharmacy_cabinet_1, class: cabinet, position: [34.5, 15.0], size: [0.6, 1.6], height: 1.8}
  - {name: pharmacy_cabinet_2, class: cabinet, position: [38.5, 15.0], size: [0.6, 1.6], height: 1.8}
  - {name: pharmacy_cart, class: medical_cart, position: [36.5, 18.5], size: [0.8, 0.5], height: 1.0}
  # ward_f
  - {name: bed_f1, class: hospital_bed, position: [40.5, 18.8], size: [1.0, 2.1], height: 0.8}
  - {name: bed_f2, class: hospital_bed, position: [42.8, 18.8], size: [1.0, 2.1], height: 0.8}
  - {name: wheelchair_f, class: wheelchair, position: [43.4, 13.0], size: [0.6, 0.7], height: 0.9}
robots:
  - {id: 0, start: [3.0, 6.0, 1.5708]}
  - {id: 1, start: [4.0, 6.0, 1.5708]}
  - {id: 2, start: [5.0, 6.0, 1.5708]}
mission:
  instruction: "Find a restroom."
  success:
    objects: [toilet]
    rooms: [restroom]
  budget_s: 1200
