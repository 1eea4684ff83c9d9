# Numbers the paper quotes for its simulated cases, with the place each comes from.
#
# Paper: "Dynamic characteristics of the pipeline inspection gauge under girth weld excitation in
# submarine pipeline" (/work/shared/paper.md). Values are copied as printed; every entry names
# section and figure. Read by pig_exudyn.report.load_paper_values().
#
# case:      velocity [m/s] and centre-of-mass position (front / middle / rear); a result case
#            matches when drive.velocity equals the velocity and body.com_offset is > 0 (front),
#            0 (middle) or < 0 (rear).
# quantity:  axial_com, vertical_com, pitch_com, axial_front, vertical_front, pitch_front
# measure:   peak_abs | max | min          value in `unit`, in `event` (record, front disc, rear disc)
#            fundamental                   frequency_hz of the amplitude spectrum
#            amplitude_peak | psd_peak     value and frequency_hz of the highest spectral peak
#            amplitude_peaks | psd_peaks   the rank-th of the `of` highest peaks, in order of frequency
#            amplitude_band | psd_band     low_hz, high_hz: where the content is "mainly distributed"
# Paper output: 1 s simulated with 250 calculation steps (Sec. 4.2), i.e. 250 Hz output.
source: >-
  Dynamic characteristics of the pipeline inspection gauge under girth weld excitation in
  submarine pipeline (MSC/ADAMS, 1 s, 250 output steps)
values:
  # ---------------------------------------------------------------- Sec. 5.1 (1) axial, centre of mass
  - {id: axial_peak_v1.5, velocity: 1.5, com: middle, quantity: axial_com, measure: peak_abs, event: record,
     value: 9.09, unit: g, where: "Sec. 5.1 (1), Fig. 6a",
     text: "the maximum axial acceleration amplitude is 9.09 g, 19.63 g and 20.06 g (Fig. 6a, d and g)"}
  - {id: axial_peak_v2.5, velocity: 2.5, com: middle, quantity: axial_com, measure: peak_abs, event: record,
     value: 19.63, unit: g, where: "Sec. 5.1 (1), Fig. 6d",
     text: "the maximum axial acceleration amplitude is 9.09 g, 19.63 g and 20.06 g (Fig. 6a, d and g)"}
  - {id: axial_peak_v3.5, velocity: 3.5, com: middle, quantity: axial_com, measure: peak_abs, event: record,
     value: 20.06, unit: g, where: "Sec. 5.1 (1), Fig. 6g",
     text: "the maximum axial acceleration amplitude is 9.09 g, 19.63 g and 20.06 g (Fig. 6a, d and g)"}
  - {id: axial_fundamental_v1.5, velocity: 1.5, com: middle, quantity: axial_com, measure: fundamental,
     frequency_hz: 9.4, unit: g, where: "Sec. 5.1 (1), Fig. 6b", text: "The fundamental frequency is 9.4 Hz"}
  - {id: axial_amplitude_peak_v1.5, velocity: 1.5, com: middle, quantity: axial_com, measure: amplitude_peak,
     value: 0.25, frequency_hz: 75.6, unit: g, where: "Sec. 5.1 (1), Fig. 6b",
     text: "the highest amplitude in the figure is 0.25 g, and the peak frequency is 75.6 Hz"}
  - {id: axial_psd_peak_v1.5, velocity: 1.5, com: middle, quantity: axial_com, measure: psd_peak,
     value: 0.45, frequency_hz: 55.31, unit: "m²/(Hz·s⁴)", where: "Sec. 5.1 (1), Fig. 6c",
     text: "The maximum power value is 0.45 m2/Hz·s4, and the peak frequency is 55.31 Hz"}
  # ---------------------------------------------------------------- Sec. 5.1 (2) pitch, centre of mass
  - {id: pitch_min_front_v1.5, velocity: 1.5, com: middle, quantity: pitch_com, measure: min, event: front disc,
     value: -7.01e4, unit: "deg/s²", where: "Sec. 5.1 (2), Fig. 7a",
     text: "the y-axis pitch acceleration is reduced to a minimum value of 7.01 × 10^4 deg/s2",
     note: "printed without a sign; a minimum of a signal swinging about zero is read as −7.01e4 deg/s²"}
  - {id: pitch_max_rear_v1.5, velocity: 1.5, com: middle, quantity: pitch_com, measure: max, event: rear disc,
     value: 7.68e4, unit: "deg/s²", where: "Sec. 5.1 (2), Fig. 7a",
     text: "When the rear sealing disc deviates from the weld, the peak value of the pitch acceleration is 7.68 × 10^4 deg/s2"}
  - {id: pitch_amplitude_peak_v1.5, velocity: 1.5, com: middle, quantity: pitch_com, measure: amplitude_peak,
     value: 9.21e3, frequency_hz: 96.43, unit: "deg/s²", where: "Sec. 5.1 (2), Fig. 7b",
     text: "The maximum amplitude is 9.21 × 10^3 deg/s2, the peak frequency is 96.43 Hz"}
  - {id: pitch_amplitude_band_v1.5, velocity: 1.5, com: middle, quantity: pitch_com, measure: amplitude_band,
     low_hz: 79.41, high_hz: 122.90, unit: "deg/s²", where: "Sec. 5.1 (2), Fig. 7b",
     text: "the main distribution interval is 79.41-122.90 Hz"}
  - {id: pitch_psd_peak_v1.5, velocity: 1.5, com: middle, quantity: pitch_com, measure: psd_peak,
     value: 7.86e5, frequency_hz: 93.32, unit: "deg²/(Hz·s⁴)", where: "Sec. 5.1 (2), Fig. 7c",
     text: "The maximum power value is 7.86 × 10^5 deg2/Hz·s4, the peak frequency is 93.32 Hz"}
  - {id: pitch_psd_band_v1.5, velocity: 1.5, com: middle, quantity: pitch_com, measure: psd_band,
     low_hz: 76.04, high_hz: 120.97, unit: "deg²/(Hz·s⁴)", where: "Sec. 5.1 (2), Fig. 7c",
     text: "the energy is mainly distributed between 76.04 Hz and 120.97 Hz"}
  # ---------------------------------------------------------------- Sec. 5.1 (3) vertical, centre of mass
  - {id: vertical_max_front_v1.5, velocity: 1.5, com: middle, quantity: vertical_com, measure: max, event: front disc,
     value: 6.06, unit: g, where: "Sec. 5.1 (3), Fig. 8a",
     text: "After the front sealing disc completely passes through the girth weld ... the vertical acceleration of the PIG is rapidly increased to a maximum value of 6.06 g"}
  - {id: vertical_max_rear_v1.5, velocity: 1.5, com: middle, quantity: vertical_com, measure: max, event: rear disc,
     value: 4.27, unit: g, where: "Sec. 5.1 (3), Fig. 8a",
     text: "The maximum vertical acceleration caused by the rear sealing disc passing through the girth weld is 4.27 g"}
  - {id: vertical_amplitude_peak_v1.5, velocity: 1.5, com: middle, quantity: vertical_com, measure: amplitude_peak,
     value: 0.57, frequency_hz: 58.62, unit: g, where: "Sec. 5.1 (3), Fig. 8b",
     text: "a distinct peak with a maximum amplitude of 0.57 g, and a peak frequency of 58.62 Hz"}
  - {id: vertical_psd_peak_v1.5, velocity: 1.5, com: middle, quantity: vertical_com, measure: psd_peak,
     value: 0.28, frequency_hz: 58.76, unit: "m²/(Hz·s⁴)", where: "Sec. 5.1 (3), Fig. 8c",
     text: "the maximum power is 0.28 m2/Hz·s4, and the peak frequency is 58.76 Hz"}
  - {id: vertical_psd_band_v1.5, velocity: 1.5, com: middle, quantity: vertical_com, measure: psd_band,
     low_hz: 38.02, high_hz: 124.43, unit: "m²/(Hz·s⁴)", where: "Sec. 5.1 (3), Fig. 8c",
     text: "the energy is mainly distributed between 38.02 Hz and 124.43 Hz"}
  # ---------------------------------------------------------------- Sec. 5.2 (2) pitch, front mark, centre of mass in the front
  - {id: pitch_front_first_pulse_com_front, velocity: 1.5, com: front, quantity: pitch_front, measure: peak_abs,
     event: front disc, value: 2.47e4, unit: "deg/s²", where: "Sec. 5.2 (2), Fig. 10a",
     text: "Two distinct pulse peaks are evident, and the amplitudes are 2.47 × 10^4 deg/s2 and 2.86 × 10^4 deg/s2",
     note: "the paper does not name the disc of each pulse: the first pulse in time is taken as the front disc's"}
  - {id: pitch_front_second_pulse_com_front, velocity: 1.5, com: front, quantity: pitch_front, measure: peak_abs,
     event: rear disc, value: 2.86e4, unit: "deg/s²", where: "Sec. 5.2 (2), Fig. 10a",
     text: "Two distinct pulse peaks are evident, and the amplitudes are 2.47 × 10^4 deg/s2 and 2.86 × 10^4 deg/s2",
     note: "the second pulse in time is taken as the rear disc's"}
  - {id: pitch_front_amplitude_peak1_com_front, velocity: 1.5, com: front, quantity: pitch_front,
     measure: amplitude_peaks, rank: 1, of: 2, value: 2.53e3, frequency_hz: 50.22, unit: "deg/s²",
     where: "Sec. 5.2 (2), Fig. 10b", text: "The first peak frequency is 50.22 Hz, and the amplitude is 2.53 × 10^3 deg/s2"}
  - {id: pitch_front_amplitude_peak2_com_front, velocity: 1.5, com: front, quantity: pitch_front,
     measure: amplitude_peaks, rank: 2, of: 2, value: 1.63e3, frequency_hz: 94.29, unit: "deg/s²",
     where: "Sec. 5.2 (2), Fig. 10b", text: "the second peak frequency is 94.29 Hz, and the amplitude is 1.63 × 10^3 deg/s2"}
  - {id: pitch_front_psd_peak1_com_front, velocity: 1.5, com: front, quantity: pitch_front,
     measure: psd_peaks, rank: 1, of: 2, value: 4.68e6, frequency_hz: 47.63, unit: "deg²/(Hz·s⁴)",
     where: "Sec. 5.2 (2), Fig. 10c", text: "the first peak frequency is 47.63 Hz, with a corresponding amplitude of 4.68 × 10^6 deg2/Hz·s4"}
  - {id: pitch_front_psd_peak2_com_front, velocity: 1.5, com: front, quantity: pitch_front,
     measure: psd_peaks, rank: 2, of: 2, value: 1.95e6, frequency_hz: 89.54, unit: "deg²/(Hz·s⁴)",
     where: "Sec. 5.2 (2), Fig. 10c", text: "the second peak frequency is 89.54 Hz, with a corresponding amplitude of 1.95 × 10^6 deg2/Hz·s4"}
  # ---------------------------------------------------------------- Sec. 5.2 (3) vertical, front mark, centre of mass in the front
  - {id: vertical_front_pulse_com_front, velocity: 1.5, com: front, quantity: vertical_front, measure: peak_abs,
     event: front disc, value: 6.92, unit: g, where: "Sec. 5.2 (3), Fig. 11a",
     text: "A significant pulse peak is visible, corresponding to an amplitude of 6.92 g, which is caused by the front sealing disc passing through the girth weld"}
  - {id: vertical_front_amplitude_peak_com_front, velocity: 1.5, com: front, quantity: vertical_front,
     measure: amplitude_peak, value: 0.65, frequency_hz: 51.24, unit: g, where: "Sec. 5.2 (3), Fig. 11b",
     text: "The maximum amplitude is 0.65 g and the frequency is 51.24 Hz"}
  - {id: vertical_front_psd_peak_com_front, velocity: 1.5, com: front, quantity: vertical_front,
     measure: psd_peak, value: 16.02, frequency_hz: 92.51, unit: "m²/(Hz·s⁴)", where: "Sec. 5.2 (3), Fig. 11c",
     text: "The maximum power value is 16.02 m2/Hz·s4 and the frequency is 92.51 Hz"}
