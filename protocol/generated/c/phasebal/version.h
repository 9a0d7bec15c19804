/** @file
 *  @brief MAVLink comm protocol built from phasebal.xml
 *  @see http://mavlink.org
 */
#pragma once
 
#ifndef MAVLINK_VERSION_H
#define MAVLINK_VERSION_H

#define MAVLINK_BUILD_DATE "xml sha256 7877d6b3a5656574"
#define MAVLINK_WIRE_PROTOCOL_VERSION "1.0"
#define MAVLINK_MAX_DIALECT_PAYLOAD_SIZE 22
 
#endif // MAVLINK_VERSION_H
