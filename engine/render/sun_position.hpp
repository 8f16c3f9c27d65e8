// Where the sun stands for a date, a local time and a place: NOAA's solar
// position equations (the NOAA Global Monitoring Laboratory's solar
// calculator, after Meeus, "Astronomical Algorithms"), accurate to about
// 0.01 degrees for years 1901-2099, with the standard atmospheric
// refraction. For the style's "light": {"sun": ...} preset.
#pragma once

namespace vedute::render {

struct SunTime {
    int year = 2000, month = 1, day = 1;  // Gregorian calendar date, local
    double hours = 12.0;                  // local time of day, 0 <= hours < 24
    double utcOffsetHours = 0.0;          // local time minus UTC (e.g. +2 for CEST)
};

struct SunPosition {
    double azimuthDeg = 0.0;    // clockwise from north, 0..360
    double elevationDeg = 0.0;  // apparent (refracted) elevation above the horizon
};

// latitude: north positive; longitude: east positive (degrees).
SunPosition sunPosition(const SunTime& t, double latitudeDeg, double longitudeDeg);

// Julian day (UT) of a Gregorian date at `hoursUt` past midnight UTC.
double julianDay(int year, int month, int day, double hoursUt);

}  // namespace vedute::render
