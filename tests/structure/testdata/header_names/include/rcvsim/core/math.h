// Planted for the header-name test: a name no other header uses.
#pragma once
